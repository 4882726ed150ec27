id: "20"
section: "2.3"
latex: |
  (\Delta u)^n = \Delta u_i n_i = (u_i^a - u_i^b) n_i,
transcription_notes: []
items:
  - item: du_n_def
    lhs: 'du_n'
    rhs: 'du(i)*n(i)'
  - item: du_n
    lhs: 'du_n'
    rhs: '(u_a(i) - u_b(i))*n(i)'
