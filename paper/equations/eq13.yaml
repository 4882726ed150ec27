id: "13"
section: "2.2"
latex: |
  \left. \begin{aligned} F^n &= k_1^n (\Delta u)^n \\ F^s &= k_1^s (\Delta u)^s \end{aligned} \right\}
transcription_notes: []
items:
  - item: Fn
    lhs: 'Fn'
    rhs: 'k1n*du_n'
  - item: Fs
    lhs: 'Fs'
    rhs: 'k1s*du_s'
