id: "6"
section: "1"
latex: |
  \mu_i = \frac{\partial \psi}{\partial \kappa_i},
transcription_notes: []
items:
  - item: couple_stress
    lhs: 'mu(i)'
    rhs: 'Diff(psi, kappa(i))'
    free: [i]
