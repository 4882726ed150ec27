id: "9"
section: "1"
latex: |
  \Delta u^{\text{et}} = 2R(\varepsilon_{ij} - \varepsilon_{ij}^p)t_i n_j + 2R^2(\kappa_i - \kappa_i^p)n_i,
transcription_notes: []
items:
  - item: du_et
    lhs: 'du_et'
    rhs: '2*R*(eps(i,j) - eps_p(i,j))*t(i)*n(j) + 2*R**2*(kappa(i) - kappa_p(i))*n(i)'
    note: '(9) uses eps_p; (48) restates it with eps_pt.'
