id: "51"
section: "3"
latex: |
  \varepsilon_2^{\text{pn}} = \varepsilon_2 - \frac{1}{(\cos \theta_{4-3n})^2} \left\{ \frac{(\Delta u^{\text{en}})_{4-3}}{2R} - (\varepsilon_1 - \varepsilon_1^{\text{pn}})(\sin \theta_{4-3n})^2 \right\}.
transcription_notes: []
items:
  - item: theta43
    lhs: 'theta43'
    rhs: '-asin((R - u3x)/(2*R))'
    note: 'Stated in the sentence before (51): $\theta = \theta_{4-3n} = -\arcsin \frac{R - u_1^3}{2R}$; u_1^3 read as u3x.'
  - item: eps2_pn
    lhs: 'eps2_pn'
    rhs: 'eps2 - 1/(cos(theta43))**2*(du_en43/(2*R) - (eps1 - eps1_pn)*(sin(theta43))**2)'
    note: 'Here \cos\theta_{4-3n} is squared (unlike the (\cos\theta) of (47)) and the divisor is 2R (not the 2R^2 of the second line of (47)), as printed.'
