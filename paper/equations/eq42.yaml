id: "42"
section: "2.4"
latex: |
  \begin{cases} u_1 = K_1^e \Delta_b, \\ u_2 = K_2^e \Delta_b, \end{cases}
transcription_notes: []
items:
  - item: u1
    lhs: 'u1'
    rhs: 'K1e*Delta_b'
  - item: u2
    lhs: 'u2'
    rhs: 'K2e*Delta_b'
