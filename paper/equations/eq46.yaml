id: "46"
section: "3"
latex: |
  \left. \begin{aligned} \kappa_1(\Delta) &= \frac{\omega_3(\Delta)}{R - u_1^3}, \\ \kappa_2(\Delta) &= \frac{\omega_1(\Delta) - \omega_4(\Delta)}{2\sqrt{3}R - \Delta}. \end{aligned} \right\}
transcription_notes: []
items:
  - item: kappa1
    lhs: 'kappa1'
    rhs: 'omega3/(R - u3x)'
    note: 'Printed u_1^3, read as u3x (x-displacement of disc 3); \omega_3(\Delta) read as omega3.'
  - item: kappa2
    lhs: 'kappa2'
    rhs: '(omega1 - omega4)/(2*sqrt(3)*R - Delta)'
