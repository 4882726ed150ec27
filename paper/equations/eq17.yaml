id: "17"
section: "2.2"
latex: |
  M = \begin{cases} k_2^m R^2 (\Delta \omega) & (k_2^m R^2 (\Delta \omega) < \mu^m R F^n) \\ \mu^m R F^n & (k_2^m R^2 (\Delta \omega) \geq \mu^m R F^n) \end{cases},
transcription_notes: []
items:
  - item: M_elastic
    lhs: 'M'
    rhs: 'k2m*R**2*dw'
    condition: 'k2m*R**2*dw < mu_m*R*Fn'
  - item: M_cap
    lhs: 'M'
    rhs: 'mu_m*R*Fn'
    condition: 'k2m*R**2*dw >= mu_m*R*Fn'
