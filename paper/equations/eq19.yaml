id: "19"
section: "2.3"
latex: |
  \Delta u_i = u_i^a - u_i^b + e_{ij3} n_j R (\omega_a + \omega_b),
transcription_notes: []
items:
  - item: du
    lhs: 'du(i)'
    rhs: 'u_a(i) - u_b(i) + e3(i,j)*n(j)*R*(omega_a + omega_b)'
    free: [i]
    note: 'u_i^a, u_i^b read as u_a(i), u_b(i); n is the unit vector from the centre of b to the contact point.'
