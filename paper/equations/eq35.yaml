id: "35"
section: "2.4"
latex: |
  \left. \begin{aligned} u &= K_1^e \Delta, \\ v &= K_2^e \Delta, \end{aligned} \right\}
transcription_notes: []
items:
  - item: u
    lhs: 'u'
    rhs: 'K1e*Delta'
  - item: v
    lhs: 'v'
    rhs: 'K2e*Delta'
  - item: K1e
    lhs: 'K1e'
    rhs: '(sqrt(3)*(k1s - k1n)*(3*k1n + k1s + 3*k2n + k2s) - (3*k1n + k1s)*(k1s - k1n + k2n - k2s))/((9*k1n + 3*k1s + k2n + 3*k2s + 4*kL)*(3*k1n + k1s + 3*k2n + k2s) - 3*(k1s - k1n + k2n - k2s)*(k1s - k1n + k2n - k2s))'
    latex: 'K_1^e = [\sqrt{3}(k_1^s - k_1^n)(3k_1^n + k_1^s + 3k_2^n + k_2^s) - (3k_1^n + k_1^s)(k_1^s - k_1^n + k_2^n - k_2^s)] / [(9k_1^n + 3k_1^s + k_2^n + 3k_2^s + 4k^L)(3k_1^n + k_1^s + 3k_2^n + k_2^s) - 3(k_1^s - k_1^n + k_2^n - k_2^s)(k_1^s - k_1^n + k_2^n - k_2^s)]'
    note: 'Printed in the sentence after (35), not in the display (latex: as printed).'
  - item: K2e
    lhs: 'K2e'
    rhs: '((9*k1n + 3*k1s + k2n + 3*k2s + 4*kL)*(3*k1n + k1s) - 3*(k1s - k1n + k2n - k2s)*(k1s - k1n + k2n - k2s))/((9*k1n + 3*k1s + k2n + 3*k2s + 4*kL)*(3*k1n + k1s + 3*k2n + k2s) - 3*(k1s - k1n + k2n - k2s)*(k1s - k1n + k2n - k2s))'
    latex: 'K_2^e = [(9k_1^n + 3k_1^s + k_2^n + 3k_2^s + 4k^L)(3k_1^n + k_1^s) - 3(k_1^s - k_1^n + k_2^n - k_2^s)(k_1^s - k_1^n + k_2^n - k_2^s)] / [(9k_1^n + 3k_1^s + k_2^n + 3k_2^s + 4k^L)(3k_1^n + k_1^s + 3k_2^n + k_2^s) - 3(k_1^s - k_1^n + k_2^n - k_2^s)(k_1^s - k_1^n + k_2^n - k_2^s)]'
    note: 'Printed in the sentence after (35), not in the display, with the same denominator as K1e (latex: as printed).'
