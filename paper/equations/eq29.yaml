id: "29"
section: "2.4"
latex: |
  d\psi^{(3-2)} = 4k_1^n u du,
transcription_notes: []
items:
  - item: dpsi32_du
    expr: '4*k1n*u'
    note: 'coefficient of du in d\psi^{(3-2)}'
