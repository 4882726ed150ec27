id: "53"
section: "3"
latex: |
  (\Delta \omega^{\text{e}})_1 = 2R \{-(\kappa_1 - \kappa_1^{\text{p}})\sin \theta_{1-3n} + (\kappa_2 - \kappa_2^{\text{p}})\cos \theta_{1-3n}\}.
transcription_notes: []
items:
  - item: theta13
    lhs: 'theta13'
    rhs: 'pi + asin((R - u3x)/(2*R))'
    note: 'Stated in the sentence before (53): $\theta = \theta_{1-3n} = \pi + \arcsin \frac{R - u_1^3}{2R}$; u_1^3 read as u3x.'
  - item: dw_e1
    lhs: 'dw_e1'
    rhs: '2*R*(-(kappa1 - kappa1_p)*sin(theta13) + (kappa2 - kappa2_p)*cos(theta13))'
