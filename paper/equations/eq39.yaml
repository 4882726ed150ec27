id: "39"
section: "2.4"
latex: |
  \begin{aligned} \psi^{\text{before}} = & k_1^n \left[\frac{1}{2} u_1 + \frac{\sqrt{3}}{2} (\Delta - u_2) \right]^2 + k_1^s \left[\frac{\sqrt{3}}{2} u_1 - \frac{1}{2} (\Delta - u_2) \right]^2 + \\ & 2k_1^n (u_1)^2 + k^L (u_1)^2 + k_2^n \left(\frac{1}{2} u_1 + \frac{\sqrt{3}}{2} u_2 \right)^2 + \\ & k_2^s \left(\frac{\sqrt{3}}{2} u_1 - \frac{1}{2} u_2 \right)^2. \end{aligned}
transcription_notes: []
items:
  - item: psi_before
    lhs: 'psi_before'
    rhs: 'k1n*(1/2*u1 + sqrt(3)/2*(Delta - u2))**2 + k1s*(sqrt(3)/2*u1 - 1/2*(Delta - u2))**2 + 2*k1n*(u1)**2 + kL*(u1)**2 + k2n*(1/2*u1 + sqrt(3)/2*u2)**2 + k2s*(sqrt(3)/2*u1 - 1/2*u2)**2'
    note: 'u_1, u_2 are u, v. Printed without a factor 1/2 per spring: each term counts the two symmetric contacts (4-3 and 4-2; 3-1 and 2-1; 5-3 and 6-2) together.'
