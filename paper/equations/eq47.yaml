id: "47"
section: "3"
latex: |
  \begin{aligned} \Delta u^{\text{en}} &= 2R(\varepsilon_{ij} - \varepsilon_{ij}^{\text{pn}})n_i n_j \\ &= 2R^2 \{(\varepsilon_1 - \varepsilon_1^{\text{pn}})(\sin \theta)^2 + (\varepsilon_2 - \varepsilon_2^{\text{pn}})(\cos \theta)\}, \end{aligned}
transcription_notes: []
items:
  - item: du_en_tensor
    lhs: 'du_en'
    rhs: '2*R*(eps(i,j) - eps_pn(i,j))*n(i)*n(j)'
    note: 'First line of (47); eps_pn here where (8) has eps_p.'
  - item: du_en
    lhs: 'du_en'
    rhs: '2*R**2*((eps1 - eps1_pn)*(sin(theta_c))**2 + (eps2 - eps2_pn)*(cos(theta_c)))'
    note: 'Second line as printed: the factor is 2R^2 (the first line has 2R), and (\cos\theta) carries no square while (\sin\theta)^2 does; with n = (-sin theta, cos theta) the first line gives 2*R*((eps1 - eps1_pn)*sin(theta_c)**2 + (eps2 - eps2_pn)*cos(theta_c)**2) (possible errors, kept as printed). The text defines n_i = (-\sin\theta, \cos\theta), t_i = (\cos\theta, \sin\theta), theta from the y axis.'
