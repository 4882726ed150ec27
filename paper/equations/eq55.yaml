id: "55"
section: "3"
latex: |
  \begin{aligned} \theta = \theta_{1-3n} = \pi + \arcsin \frac{R - u_1^3}{2R} \text{ 时, 由式 (48) 得到} \\ (\Delta u^{\text{et}})_{1-3} &= R \{-(\varepsilon_1 - \varepsilon_1^{\text{pt}}) + (\varepsilon_2 - \varepsilon_2^{\text{pt}})\} \sin 2\theta_{1-3n} + \\ &\quad 2R^2 \{-(\kappa_1 - \kappa_1^{\text{p}})\sin \theta_{1-3n} + (\kappa_2 - \kappa_2^{\text{p}})\cos \theta_{1-3n}\}. \end{aligned}
transcription_notes:
  - 'The OCR display of (55) also holds the end of the preceding sentence: "\theta = \theta_{1-3n} = \pi + \arcsin \frac{R - u_1^3}{2R} \text{ 时, 由式 (48) 得到}" (the condition of the text); it is kept verbatim in latex.'
items:
  - item: theta13_repeat
    lhs: 'theta13'
    rhs: 'pi + asin((R - u3x)/(2*R))'
    note: 'The condition text inside the display; the same as the definition before (53). u_1^3 read as u3x.'
  - item: du_et13
    lhs: 'du_et13'
    rhs: 'R*(-(eps1 - eps1_pt) + (eps2 - eps2_pt))*sin(2*theta13) + 2*R**2*(-(kappa1 - kappa1_p)*sin(theta13) + (kappa2 - kappa2_p)*cos(theta13))'
