id: "32"
section: "2.4"
latex: |
  d\psi^{(5-3)} = d\psi^{(6-2)} = k^L u du.
transcription_notes: []
items:
  - item: dpsi53_du
    expr: 'kL*u'
    note: 'coefficient of du in d\psi^{(5-3)}'
  - item: dpsi62_du
    expr: 'kL*u'
    note: 'coefficient of du in d\psi^{(6-2)}'
