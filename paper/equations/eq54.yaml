id: "54"
section: "3"
latex: |
  \begin{aligned} (\Delta u^{\text{et}})_{4-3} &= R \{-(\varepsilon_1 - \varepsilon_1^{\text{pt}}) + (\varepsilon_2 - \varepsilon_2^{\text{pt}})\} \sin 2\theta_{4-3n} + \\ &\quad 2R^2 \{-(\kappa_1 - \kappa_1^{\text{p}})\sin \theta_{4-3n} + (\kappa_2 - \kappa_2^{\text{p}})\cos \theta_{4-3n}\}. \end{aligned}
transcription_notes: []
items:
  - item: du_et43
    lhs: 'du_et43'
    rhs: 'R*(-(eps1 - eps1_pt) + (eps2 - eps2_pt))*sin(2*theta43) + 2*R**2*(-(kappa1 - kappa1_p)*sin(theta43) + (kappa2 - kappa2_p)*cos(theta43))'
    note: '(48) at theta_c = theta43 (restated in the sentence before (54) as -\arcsin((R - u_1^3)/(2R))).'
