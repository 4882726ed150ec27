id: "33"
section: "2.4"
latex: |
  F \cdot d\Delta = \left\{ \frac{1}{2} k_1^n (u + \sqrt{3}\Delta - \sqrt{3}v) + \frac{1}{2} k_1^s (3u - \sqrt{3}\Delta + \sqrt{3}v) + 4k_1^n u + \frac{1}{2} k_2^n (u + \sqrt{3}v) + \frac{1}{2} k_2^s (3u - \sqrt{3}v) + 2k^L u \right\} du + \left\{ \frac{1}{2} k_1^n (-\sqrt{3}u - 3\Delta + 3v) + \frac{1}{2} k_1^s (\sqrt{3}u - \Delta + v) + \frac{1}{2} k_2^n (\sqrt{3}u + 3v) - \frac{1}{2} k_2^s (\sqrt{3}u - v) \right\} dv + \left[\frac{1}{2} k_1^n (\sqrt{3}u + 3\Delta - 3v) - \frac{1}{2} k_1^s (\sqrt{3}u - \Delta + v) \right] d\Delta.
transcription_notes: []
items:
  - item: eq33_du
    expr: '1/2*k1n*(u + sqrt(3)*Delta - sqrt(3)*v) + 1/2*k1s*(3*u - sqrt(3)*Delta + sqrt(3)*v) + 4*k1n*u + 1/2*k2n*(u + sqrt(3)*v) + 1/2*k2s*(3*u - sqrt(3)*v) + 2*kL*u'
    note: 'coefficient of du on the right side; the left side is F*dDelta.'
  - item: eq33_dv
    expr: '1/2*k1n*(-sqrt(3)*u - 3*Delta + 3*v) + 1/2*k1s*(sqrt(3)*u - Delta + v) + 1/2*k2n*(sqrt(3)*u + 3*v) - 1/2*k2s*(sqrt(3)*u - v)'
    note: 'coefficient of dv on the right side.'
  - item: eq33_dDelta
    expr: '1/2*k1n*(sqrt(3)*u + 3*Delta - 3*v) - 1/2*k1s*(sqrt(3)*u - Delta + v)'
    note: 'coefficient of dDelta on the right side (printed last, in square brackets).'
