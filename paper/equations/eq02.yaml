id: "2"
section: "1"
latex: |
  \kappa_i = \omega_i.
transcription_notes:
  - 'Printed \kappa_i = \omega_i; the comma of the derivative \omega_{,i} appears lost in the OCR (the text of Sec. 3 defines \kappa_i = \partial\omega/\partial x_i). Read as D(omega, i).'
items:
  - item: kappa
    lhs: 'kappa(i)'
    rhs: 'D(omega, i)'
    free: [i]
