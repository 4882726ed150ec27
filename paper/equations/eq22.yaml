id: "22"
section: "2.3"
latex: |
  \Delta \omega = \omega_a - \omega_b.
transcription_notes: []
items:
  - item: dw
    lhs: 'dw'
    rhs: 'omega_a - omega_b'
