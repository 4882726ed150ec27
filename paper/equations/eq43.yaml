id: "43"
section: "2.4"
latex: |
  F = \frac{1}{2} \left[k_2^n (\sqrt{3} K_1^e + 3 - 3 K_2^e) - k_2^s (\sqrt{3} K_1^e - 1 + K_2^e) \right] \Delta_b.
transcription_notes: []
items:
  - item: F_after
    lhs: 'F'
    rhs: '1/2*(k2n*(sqrt(3)*K1e + 3 - 3*K2e) - k2s*(sqrt(3)*K1e - 1 + K2e))*Delta_b'
    note: '(34) with k1 -> k2 and u = K1e*Delta_b, v = K2e*Delta_b, Delta = Delta_b.'
