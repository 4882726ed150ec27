id: "57"
section: "3"
latex: |
  \mu_i = \frac{NR^4}{V} (k^{\text{t}} + k^{\text{r}})(\kappa_j - \kappa_j^{\text{p}}).
transcription_notes: []
items:
  - item: mu
    lhs: 'mu(i)'
    rhs: 'N*R**4/V*(kt + kr)*(kappa(j) - kappa_p(j))'
    free: [i]
    note: 'As printed, the free index i of the left side does not appear on the right, which carries the index j (no delta(i,j) and no sum partner): from (12) with Phi = N/(2*pi) one expects (kappa(i) - kappa_p(i)). Kept as printed.'
