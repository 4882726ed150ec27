id: "25"
section: "2.4"
latex: |
  dW = F \cdot d\Delta,
transcription_notes: []
items:
  - item: work
    lhs: 'dW'
    rhs: 'F*dDelta'
    note: 'F \cdot d\Delta read as a product.'
