id: "14"
section: "2.2"
latex: |
  F^n = k_2^n (\Delta u)^n,
transcription_notes: []
items:
  - item: Fn
    lhs: 'Fn'
    rhs: 'k2n*du_n'
