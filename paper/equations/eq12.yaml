id: "12"
section: "1"
latex: |
  \mu_i = \frac{2R^4}{V} (k^t + k^r) (\kappa_j - \kappa_j^p) \int_{\Omega} n_i n_j \Phi(n) dn,
transcription_notes: []
items:
  - item: mu
    lhs: 'mu(i)'
    rhs: '2*R**4/V*(kt + kr)*(kappa(j) - kappa_p(j))*Int(n(i)*n(j)*Phi)'
    free: [i]
    note: 'Printed factor 2R^4/V (compare 2R^2/V in (11)) and (k^t + k^r) kept as printed.'
