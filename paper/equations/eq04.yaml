id: "4"
section: "1"
latex: |
  \mu_{i,i} - e_{ij3}\sigma_{ij} = 0.
transcription_notes: []
items:
  - item: moment_balance
    lhs: 'D(mu(i), i) - e3(i,j)*sigma(i,j)'
    rhs: '0'
