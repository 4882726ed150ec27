id: "10"
section: "1"
latex: |
  \Delta \omega^e = 2R(\kappa_i - \kappa_i^p)n_i,
transcription_notes: []
items:
  - item: dw_e
    lhs: 'dw_e'
    rhs: '2*R*(kappa(i) - kappa_p(i))*n(i)'
