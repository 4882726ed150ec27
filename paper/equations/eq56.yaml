id: "56"
section: "3"
latex: |
  \begin{aligned} \sigma_{ij} &= \frac{NR^2}{4V} \{k^n (\delta_{ij}\delta_{kl} + \delta_{ik}\delta_{jl} + \delta_{il}\delta_{jk})(\varepsilon_{kl} - \varepsilon_{kl}^{\text{pn}}) + \\ &\quad k^{\text{t}} (3\delta_{ik}\delta_{jl} - \delta_{ij}\delta_{kl} - \delta_{il}\delta_{jk})(\varepsilon_{kl} - \varepsilon_{kl}^{\text{pt}})\}, \end{aligned}
transcription_notes: []
items:
  - item: Phi
    lhs: 'Phi'
    rhs: 'N/(2*pi)'
    note: 'Stated in the sentence before (56): $\Phi(n) = N/(2\pi)$ (isotropic contact density, N contacts per particle).'
  - item: sigma
    lhs: 'sigma(i,j)'
    rhs: 'N*R**2/(4*V)*(kn*(delta(i,j)*delta(k,l) + delta(i,k)*delta(j,l) + delta(i,l)*delta(j,k))*(eps(k,l) - eps_pn(k,l)) + kt*(3*delta(i,k)*delta(j,l) - delta(i,j)*delta(k,l) - delta(i,l)*delta(j,k))*(eps(k,l) - eps_pt(k,l)))'
    free: [i, j]
