id: "11"
section: "1"
latex: |
  \sigma_{ij} = \frac{2R^2}{V} \left\{ k^n (\varepsilon_{kl} - \varepsilon_{kl}^{\text{pn}}) \int_{\Omega} n_i n_j n_k n_l \Phi(n) dn + k^t (\varepsilon_{kl} - \varepsilon_{kl}^{\text{pt}}) \int_{\Omega} t_i n_j t_k n_l \Phi(n) dn \right\},
transcription_notes: []
items:
  - item: sigma
    lhs: 'sigma(i,j)'
    rhs: '2*R**2/V*(kn*(eps(k,l) - eps_pn(k,l))*Int(n(i)*n(j)*n(k)*n(l)*Phi) + kt*(eps(k,l) - eps_pt(k,l))*Int(t(i)*n(j)*t(k)*n(l)*Phi))'
    free: [i, j]
    note: '\int_\Omega (...) \Phi(n) dn read as Int((...)*Phi): the density Phi is written inside Int as printed. The text says (11)-(12) follow from (1)-(9).'
