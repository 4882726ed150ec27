id: "24"
section: "2.4"
latex: |
  dW = d\psi + D.
transcription_notes: []
items:
  - item: energy_balance
    lhs: 'dW'
    rhs: 'dpsi + Dis'
    note: 'D (dissipation) read as Dis; the text says it is 0 in this stage.'
