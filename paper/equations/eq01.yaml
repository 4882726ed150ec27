id: "1"
section: "1"
latex: |
  \varepsilon_{ij} = u_{i,j} + e_{ij3}\omega,
transcription_notes: []
items:
  - item: eps
    lhs: 'eps(i,j)'
    rhs: 'D(u(i), j) + e3(i,j)*omega'
    free: [i, j]
    note: 'u_{i,j} read as D(u(i), j); e_{ij3} as e3(i,j).'
