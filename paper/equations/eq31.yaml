id: "31"
section: "2.4"
latex: |
  d\psi^{(2-1)} = \left[\frac{1}{4} k_2^n (u + \sqrt{3}v) + \frac{1}{4} k_2^s (3u - \sqrt{3}v) \right] du + \left\{ \left[\frac{1}{4} k_2^n (\sqrt{3}u + 3v) - \frac{1}{4} k_2^s (\sqrt{3}u - v) \right] \right\} dv,
transcription_notes: []
items:
  - item: dpsi21_du
    expr: '1/4*k2n*(u + sqrt(3)*v) + 1/4*k2s*(3*u - sqrt(3)*v)'
    note: 'coefficient of du in d\psi^{(2-1)}; (31) is printed identical to (30).'
  - item: dpsi21_dv
    expr: '1/4*k2n*(sqrt(3)*u + 3*v) - 1/4*k2s*(sqrt(3)*u - v)'
    note: 'coefficient of dv in d\psi^{(2-1)}'
