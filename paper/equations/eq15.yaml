id: "15"
section: "2.2"
latex: |
  F^s = \begin{cases} k_2^s (\Delta u)^s & (k_2^s (\Delta u)^s < \mu^s F^n) \\ \mu^s F^n & (k_2^s (\Delta u)^s \geq \mu^s F^n) \end{cases},
transcription_notes: []
items:
  - item: Fs_elastic
    lhs: 'Fs'
    rhs: 'k2s*du_s'
    condition: 'k2s*du_s < mu_s*Fn'
  - item: Fs_cap
    lhs: 'Fs'
    rhs: 'mu_s*Fn'
    condition: 'k2s*du_s >= mu_s*Fn'
    note: 'As printed, no absolute values: the cap applies to a positive shear displacement only.'
