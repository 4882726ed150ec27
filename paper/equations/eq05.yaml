id: "5"
section: "1"
latex: |
  \sigma_{ij} = \frac{\partial \psi}{\partial \varepsilon_{ij}},
transcription_notes: []
items:
  - item: stress
    lhs: 'sigma(i,j)'
    rhs: 'Diff(psi, eps(i,j))'
    free: [i, j]
