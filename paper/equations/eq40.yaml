id: "40"
section: "2.4"
latex: |
  \begin{aligned} \psi^{\text{after}} = & k_2^n \left(\frac{1}{2} u_1 + \frac{\sqrt{3}}{2} (\Delta - u_2) \right)^2 + k_2^s \left(\frac{\sqrt{3}}{2} u_1 - \frac{1}{2} (\Delta - u_2) \right)^2 + \\ & 2k_2^n (u_1)^2 + k^L (u_1)^2 + k_2^n \left(\frac{1}{2} u_1 + \frac{\sqrt{3}}{2} u_2 \right)^2 + \\ & k_2^s \left(\frac{\sqrt{3}}{2} u_1 - \frac{1}{2} u_2 \right)^2 + 4k_2^m R^2 \theta^2. \end{aligned}
transcription_notes: []
items:
  - item: psi_after
    lhs: 'psi_after'
    rhs: 'k2n*(1/2*u1 + sqrt(3)/2*(Delta - u2))**2 + k2s*(sqrt(3)/2*u1 - 1/2*(Delta - u2))**2 + 2*k2n*(u1)**2 + kL*(u1)**2 + k2n*(1/2*u1 + sqrt(3)/2*u2)**2 + k2s*(sqrt(3)/2*u1 - 1/2*u2)**2 + 4*k2m*R**2*theta**2'
    note: 'The rotational term 4*k2m*R**2*theta**2 equals (1/2)*k2m*R**2*((2*theta)**2 + (2*theta)**2), i.e. the contacts 4-3 and 3-1 of (38) only; the contacts 4-2 and 2-1 (relative rotation theta each, disc 2 not rotating) are not counted (possible error, kept as printed). The same u1, u2 as in (39) are used (no displacement jump at breakage).'
