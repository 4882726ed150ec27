id: "44"
section: "3"
latex: |
  \varepsilon_1(\Delta) = \frac{u^{(3)}(\Delta) - R - (-R)}{2R} = \frac{u_x^{(3)}(\Delta)}{2R},
transcription_notes: []
items:
  - item: eps1_raw
    lhs: 'eps1'
    rhs: '(u3x - R - (-R))/(2*R)'
    note: 'Printed u^{(3)}(\Delta) in the first member, read as u3x; the argument (\Delta) of eps1 and u3x is dropped.'
  - item: eps1
    lhs: 'eps1'
    rhs: 'u3x/(2*R)'
    note: 'Printed u_x^{(3)}(\Delta). As printed, "- R - (-R)" cancels, so the two members agree.'
