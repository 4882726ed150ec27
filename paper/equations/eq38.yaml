id: "38"
section: "2.4"
latex: |
  \begin{cases} (\Delta\omega)_{4-3} = \omega_4 - \omega_3 = -2\theta, \\ (\Delta\omega)_{3-1} = \omega_3 - \omega_1 = 2\theta. \end{cases}
transcription_notes: []
items:
  - item: dw43_def
    lhs: 'dw43'
    rhs: 'omega4 - omega3'
  - item: dw43
    lhs: 'dw43'
    rhs: '-2*theta'
  - item: dw31_def
    lhs: 'dw31'
    rhs: 'omega3 - omega1'
  - item: dw31
    lhs: 'dw31'
    rhs: '2*theta'
    note: 'The text: discs 4 and 1 rotate clockwise by theta, disc 3 counter-clockwise by theta, disc 2 does not rotate. Only the contacts 4-3 and 3-1 are listed (not 4-2 and 2-1).'
