id: "26"
section: "2.4"
latex: |
  d\psi = d\psi^{(4-3)} + d\psi^{(4-2)} + d\psi^{(3-2)} + d\psi^{(3-1)} + d\psi^{(2-1)} + d\psi^{(5-3)} + d\psi^{(6-2)},
transcription_notes: []
items:
  - item: dpsi_sum
    lhs: 'dpsi'
    rhs: 'dpsi43 + dpsi42 + dpsi32 + dpsi31 + dpsi21 + dpsi53 + dpsi62'
