id: "52"
section: "3"
latex: |
  (\Delta \omega^{\text{e}})_4 = 2R \{-(\kappa_1 - \kappa_1^{\text{p}})\sin \theta_{4-3n} + (\kappa_2 - \kappa_2^{\text{p}})\cos \theta_{4-3n}\}.
transcription_notes: []
items:
  - item: dw_e4
    lhs: 'dw_e4'
    rhs: '2*R*(-(kappa1 - kappa1_p)*sin(theta43) + (kappa2 - kappa2_p)*cos(theta43))'
    note: '(49) at theta_c = theta43 (= -asin((R - u3x)/(2*R)), stated in the sentence before (52)).'
