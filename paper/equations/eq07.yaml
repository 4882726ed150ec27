id: "7"
section: "1"
latex: |
  \frac{\partial \psi}{\partial \varepsilon_{ij}^p} \delta \varepsilon_{ij}^p + \frac{\partial \psi}{\partial \kappa_i^p} \delta \kappa_i^p + D = 0,
transcription_notes: []
items:
  - item: dissipation
    lhs: 'Diff(psi, eps_p(i,j))*d_eps_p(i,j) + Diff(psi, kappa_p(i))*d_kappa_p(i) + Dis'
    rhs: '0'
    note: 'The printed increments are \delta\varepsilon_{ij}^p and \delta\kappa_i^p (read as d_eps_p, d_kappa_p); D is the dissipation (code name Dis). As printed, the sign convention makes Dis = -(...); the text states that the dissipation must be positive when plastic deformation occurs.'
