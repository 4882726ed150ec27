id: "27"
section: "2.4"
latex: |
  d\psi^{(4-3)} = \left[\frac{1}{4} k_1^n (u + \sqrt{3}\Delta - \sqrt{3}v) + \frac{1}{4} k_1^s (3u - \sqrt{3}\Delta + \sqrt{3}v) \right] du + \left[\frac{1}{4} k_1^n (\sqrt{3}u + 3\Delta - 3v) - \frac{1}{4} k_1^s (\sqrt{3}u - \Delta + v) \right] d\Delta + \left[\frac{1}{4} k_1^n (-\sqrt{3}u - 3\Delta + 3v) + \frac{1}{4} k_1^s (\sqrt{3}u - \Delta + v) \right] dv,
transcription_notes: []
items:
  - item: dpsi43_du
    expr: '1/4*k1n*(u + sqrt(3)*Delta - sqrt(3)*v) + 1/4*k1s*(3*u - sqrt(3)*Delta + sqrt(3)*v)'
    note: 'coefficient of du in d\psi^{(4-3)}'
  - item: dpsi43_dDelta
    expr: '1/4*k1n*(sqrt(3)*u + 3*Delta - 3*v) - 1/4*k1s*(sqrt(3)*u - Delta + v)'
    note: 'coefficient of d\Delta in d\psi^{(4-3)}'
  - item: dpsi43_dv
    expr: '1/4*k1n*(-sqrt(3)*u - 3*Delta + 3*v) + 1/4*k1s*(sqrt(3)*u - Delta + v)'
    note: 'coefficient of dv in d\psi^{(4-3)}'
