id: "45"
section: "3"
latex: |
  \varepsilon_2(\Delta) = \frac{v^{(3)}(\Delta)}{2R},
transcription_notes: []
items:
  - item: eps2
    lhs: 'eps2'
    rhs: 'u3y/(2*R)'
    note: 'Printed v^{(3)}(\Delta), read as u3y (the y-displacement of disc 3).'
