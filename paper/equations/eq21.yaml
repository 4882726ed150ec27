id: "21"
section: "2.3"
latex: |
  (\Delta u)^s = \Delta u_i t_i = [u_i^a - u_i^b + e_{ij3} n_j R(\omega_a + \omega_b)] t_i.
transcription_notes: []
items:
  - item: du_s_def
    lhs: 'du_s'
    rhs: 'du(i)*t(i)'
    note: 'The first member of (21), \Delta u_i t_i.'
  - item: du_s
    lhs: 'du_s'
    rhs: '(u_a(i) - u_b(i) + e3(i,j)*n(j)*R*(omega_a + omega_b))*t(i)'
