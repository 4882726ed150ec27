id: "34"
section: "2.4"
latex: |
  F = \frac{1}{2} k_1^n (\sqrt{3}u + 3\Delta - 3v) - \frac{1}{2} k_1^s (\sqrt{3}u - \Delta + v),
transcription_notes: []
items:
  - item: F
    lhs: 'F'
    rhs: '1/2*k1n*(sqrt(3)*u + 3*Delta - 3*v) - 1/2*k1s*(sqrt(3)*u - Delta + v)'
