id: "36"
section: "2.4"
latex: |
  C_N = k_1^n (\Delta u)_b^{(3-2)n} = 2k_1^n u_b = 2k_1^n K_1^e \Delta_b,
transcription_notes: []
items:
  - item: C_N_ub
    lhs: 'C_N'
    rhs: '2*k1n*u_b'
    note: 'The first member, C_N = k_1^n (\Delta u)_b^{(3-2)n}, has no code symbol; (\Delta u)_b^{(3-2)n} = 2u_b is implied.'
  - item: C_N_Delta_b
    lhs: 'C_N'
    rhs: '2*k1n*K1e*Delta_b'
