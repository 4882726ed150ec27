id: "16"
section: "2.2"
latex: |
  M = k_1^m R^2 (\Delta \omega),
transcription_notes: []
items:
  - item: M
    lhs: 'M'
    rhs: 'k1m*R**2*dw'
