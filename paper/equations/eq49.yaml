id: "49"
section: "3"
latex: |
  \Delta \omega^{\text{e}} = 2R \{-(\kappa_1 - \kappa_1^{\text{p}})\sin \theta + (\kappa_2 - \kappa_2^{\text{p}})\cos \theta\}.
transcription_notes: []
items:
  - item: dw_e
    lhs: 'dw_e'
    rhs: '2*R*(-(kappa1 - kappa1_p)*sin(theta_c) + (kappa2 - kappa2_p)*cos(theta_c))'
