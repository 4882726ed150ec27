id: "8"
section: "1"
latex: |
  \Delta u^{\text{en}} = 2R(\varepsilon_{ij} - \varepsilon_{ij}^p)n_i n_j,
transcription_notes: []
items:
  - item: du_en
    lhs: 'du_en'
    rhs: '2*R*(eps(i,j) - eps_p(i,j))*n(i)*n(j)'
    note: '(8) uses the plastic strain eps_p; (47) restates it with eps_pn.'
