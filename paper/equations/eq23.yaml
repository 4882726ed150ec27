id: "23"
section: "2.4"
latex: |
  \left. \begin{aligned} u_x^{(2)} &= -u_x^{(3)} = u, \\ u_y^{(2)} &= u_y^{(3)} = v, \end{aligned} \right\}
transcription_notes: []
items:
  - item: u2x
    lhs: 'u2x'
    rhs: 'u'
  - item: u3x
    lhs: 'u3x'
    rhs: '-u'
  - item: u2y
    lhs: 'u2y'
    rhs: 'v'
  - item: u3y
    lhs: 'u3y'
    rhs: 'v'
