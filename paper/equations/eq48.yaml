id: "48"
section: "3"
latex: |
  \begin{aligned} \Delta u^{\text{et}} &= 2R(\varepsilon_{ij} - \varepsilon_{ij}^{\text{pt}})t_i n_j + 2R^2(\kappa_i - \kappa_i^{\text{p}})n_i \\ &= R \{-(\varepsilon_1 - \varepsilon_1^{\text{pt}})\sin 2\theta + (\varepsilon_2 - \varepsilon_2^{\text{pt}})\sin 2\theta\} + \\ &\quad 2R^2 \{-(\kappa_1 - \kappa_1^{\text{p}})\sin \theta + (\kappa_2 - \kappa_2^{\text{p}})\cos \theta\}, \end{aligned}
transcription_notes: []
items:
  - item: du_et_tensor
    lhs: 'du_et'
    rhs: '2*R*(eps(i,j) - eps_pt(i,j))*t(i)*n(j) + 2*R**2*(kappa(i) - kappa_p(i))*n(i)'
    note: 'First line of (48); eps_pt here where (9) has eps_p.'
  - item: du_et
    lhs: 'du_et'
    rhs: 'R*(-(eps1 - eps1_pt)*sin(2*theta_c) + (eps2 - eps2_pt)*sin(2*theta_c)) + 2*R**2*(-(kappa1 - kappa1_p)*sin(theta_c) + (kappa2 - kappa2_p)*cos(theta_c))'
