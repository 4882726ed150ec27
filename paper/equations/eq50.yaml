id: "50"
section: "3"
latex: |
  \varepsilon_1^{\text{pn}} = \varepsilon_1(\Delta) - \frac{1}{2R} \frac{f^{\text{L}}(\Delta)}{k^{\text{L}}}.
transcription_notes: []
items:
  - item: eps1_pn
    lhs: 'eps1_pn'
    rhs: 'eps1 - 1/(2*R)*fL/kL'
    note: 'Obtained "from (47) at theta = pi/2" with the lateral contact displacement du_en = fL/kL. f^L(\Delta) read as fL. The factor 1/(2R) matches the 2R of the first line of (47), not the 2R^2 of its second line.'
