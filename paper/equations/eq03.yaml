id: "3"
section: "1"
latex: |
  \sigma_{ij,j} = 0,
transcription_notes: []
items:
  - item: force_balance
    lhs: 'D(sigma(i,j), j)'
    rhs: '0'
    free: [i]
