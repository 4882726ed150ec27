id: "41"
section: "2.4"
latex: |
  \theta_b = \frac{1}{2R} \sqrt{\frac{(k_1^n - k_2^n) \left(\frac{1}{2} K_1^e + \frac{\sqrt{3}}{2} (1 - K_2^e) \right)^2 + (k_1^s - k_2^s) \left(\frac{\sqrt{3}}{2} K_1^e - \frac{1}{2} (1 - K_2^e) \right)^2}{k_2^m}} \Delta_b.
transcription_notes: []
items:
  - item: theta_b
    lhs: 'theta_b'
    rhs: '1/(2*R)*sqrt(((k1n - k2n)*(1/2*K1e + sqrt(3)/2*(1 - K2e))**2 + (k1s - k2s)*(sqrt(3)/2*K1e - 1/2*(1 - K2e))**2)/k2m)*Delta_b'
    note: 'Setting (39) = (40) with (42) also leaves the term 2*(k1n - k2n)*K1e**2 of the contact 3-2 under the root; it does not appear in the print (possible error, kept as printed).'
