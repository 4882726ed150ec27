id: "37"
section: "2.4"
latex: |
  C_s = k_1^s [(\Delta u)_b^{(4-3)s}] = k_1^s \left[\frac{\sqrt{3}}{2} u_b - \frac{1}{2} (\Delta_b - v_b) \right] = k_1^s \left[\frac{\sqrt{3}}{2} K_1^e - \frac{1}{2} (1 - K_2^e) \right] \Delta_b,
transcription_notes: []
items:
  - item: C_S_uv
    lhs: 'C_S'
    rhs: 'k1s*(sqrt(3)/2*u_b - 1/2*(Delta_b - v_b))'
    note: 'Printed C_s (lower-case s) here and in Sec. 2.2, C_S in Sec. 4. The first member k_1^s[(\Delta u)_b^{(4-3)s}] has no code symbol. The text after (37) names (\Delta u)_b^{(3-2)s} as the shear displacement of contact 4-3, whereas the equation has (4-3)s.'
  - item: C_S_Delta_b
    lhs: 'C_S'
    rhs: 'k1s*(sqrt(3)/2*K1e - 1/2*(1 - K2e))*Delta_b'
