# Symbols used by the transcription in paper/equations/*.yaml.
# code: the name used in the parseable forms (`lhs`, `rhs`, `expr`); latex: as printed;
# unit: SI unit in the paper's 3-D reading (forces in N, stiffnesses in N/m), "1" = dimensionless.
# Parseable forms are Python expression syntax restricted to + - * / **, numbers, these names,
# and the functions sqrt sin cos tan asin acos atan Abs; pi is the constant.
# Index notation (Sec. 1 and (56)-(57)): see paper/README.md.
symbols:
  # --- stiffnesses, strengths, friction (Sec. 2.2, Sec. 4) ---
  k1n: {latex: 'k_1^n', unit: N/m, meaning: normal stiffness of the bonded contacts 4-3, 4-2, 3-2 before breakage, eq: '13'}
  k1s: {latex: 'k_1^s', unit: N/m, meaning: shear stiffness of the bonded contacts before breakage, eq: '13'}
  k1m: {latex: 'k_1^m', unit: N/m, meaning: rotational spring coefficient before breakage (M = k1m R^2 dw), eq: '16'}
  k2n: {latex: 'k_2^n', unit: N/m, meaning: normal stiffness after breakage and of the contacts with disc 1, eq: '14'}
  k2s: {latex: 'k_2^s', unit: N/m, meaning: shear stiffness after breakage and of the contacts with disc 1, eq: '15'}
  k2m: {latex: 'k_2^m', unit: N/m, meaning: rotational spring coefficient after breakage, eq: '17'}
  kL: {latex: 'k^L', unit: N/m, meaning: lateral spring coefficient of discs 5 and 6, eq: '18'}
  mu_s: {latex: '\mu^s', unit: '1', meaning: sliding friction coefficient, eq: '15'}
  mu_m: {latex: '\mu^m', unit: '1', meaning: moment (rolling) friction coefficient, eq: '17'}
  muL: {latex: '\mu^L', unit: '1', meaning: lateral friction coefficient, eq: '18'}
  sigmaL: {latex: '\sigma^L', unit: N/m**2, meaning: maximum stress the lateral discs can provide (stated to be a stress), eq: '18'}
  muL_sigmaL: {latex: '\mu^L\sigma^L', unit: N/m, meaning: the product given as one parameter in Sec. 4 (unit chosen so that R muL sigmaL is a force), eq: '18'}
  C_N: {latex: 'C_N', unit: N, meaning: tensile strength of a bonded contact, eq: '13'}
  C_S: {latex: 'C_S', unit: N, meaning: brittle shear strength of a bonded contact, eq: '13'}
  M_C: {latex: 'M_C', unit: N*m, meaning: moment strength of a bonded contact, eq: '16'}
  R: {latex: 'R', unit: m, meaning: disc radius, eq: '8'}
  alpha: {latex: '\alpha', unit: '1', meaning: ratio k1/k2 (Sec. 4), eq: params}
  beta: {latex: '\beta', unit: '1', meaning: ratio k2n/k2s (Sec. 4), eq: params}
  # --- contact kinematics and forces (Sec. 2.2-2.3) ---
  Fn: {latex: 'F^n', unit: N, meaning: normal contact force, eq: '13'}
  Fs: {latex: 'F^s', unit: N, meaning: shear contact force, eq: '13'}
  M: {latex: 'M', unit: N*m, meaning: contact moment, eq: '16'}
  FL: {latex: 'F^L', unit: N, meaning: lateral force of disc 5 (6) on disc 3 (2), eq: '18'}
  du_n: {latex: '(\Delta u)^n', unit: m, meaning: relative normal displacement at a contact, eq: '20'}
  du_s: {latex: '(\Delta u)^s', unit: m, meaning: relative tangential displacement at a contact, eq: '21'}
  du_L: {latex: '(\Delta u)^L', unit: m, meaning: displacement of the lateral spring, eq: '18'}
  dw: {latex: '\Delta\omega', unit: '1', meaning: relative rotation at a contact, eq: '22'}
  ua_x: {latex: 'u_x^a', unit: m, meaning: x-displacement of the centre of disc a, eq: '19'}
  ua_y: {latex: 'u_y^a', unit: m, meaning: y-displacement of the centre of disc a, eq: '19'}
  ub_x: {latex: 'u_x^b', unit: m, meaning: x-displacement of the centre of disc b, eq: '19'}
  ub_y: {latex: 'u_y^b', unit: m, meaning: y-displacement of the centre of disc b, eq: '19'}
  omega_a: {latex: '\omega_a', unit: '1', meaning: rotation of disc a (counter-clockwise positive), eq: '19'}
  omega_b: {latex: '\omega_b', unit: '1', meaning: rotation of disc b, eq: '19'}
  n_x: {latex: 'n_x', unit: '1', meaning: x-component of the unit vector from the centre of b to the contact point, eq: '19'}
  n_y: {latex: 'n_y', unit: '1', meaning: y-component of that unit vector, eq: '19'}
  t_x: {latex: 't_x', unit: '1', meaning: x-component of the contact tangent, eq: '21'}
  t_y: {latex: 't_y', unit: '1', meaning: y-component of the contact tangent, eq: '21'}
  du_x: {latex: '\Delta u_x', unit: m, meaning: x-component of the relative displacement (19), eq: '19'}
  du_y: {latex: '\Delta u_y', unit: m, meaning: y-component of the relative displacement (19), eq: '19'}
  # --- the assembly (Sec. 2.4) ---
  Delta: {latex: '\Delta', unit: m, meaning: prescribed vertical displacement of disc 4, eq: '25'}
  F: {latex: 'F', unit: N, meaning: vertical force on disc 4 conjugate to Delta, eq: '25'}
  u: {latex: 'u', unit: m, meaning: 'u_x^(2) = -u_x^(3) (23)', eq: '23'}
  v: {latex: 'v', unit: m, meaning: 'u_y^(2) = u_y^(3) (23)', eq: '23'}
  u1: {latex: 'u_1', unit: m, meaning: 'the same as u, as written in (39)-(42)', eq: '39'}
  u2: {latex: 'u_2', unit: m, meaning: 'the same as v, as written in (39)-(42)', eq: '39'}
  u2x: {latex: 'u_x^{(2)}', unit: m, meaning: x-displacement of disc 2, eq: '23'}
  u3x: {latex: 'u_x^{(3)}', unit: m, meaning: 'x-displacement of disc 3 (also written u^{(3)} and u_1^3 in Sec. 3)', eq: '23'}
  u2y: {latex: 'u_y^{(2)}', unit: m, meaning: y-displacement of disc 2, eq: '23'}
  u3y: {latex: 'u_y^{(3)}', unit: m, meaning: 'y-displacement of disc 3 (written v^{(3)} in (45))', eq: '23'}
  K1e: {latex: 'K_1^e', unit: '1', meaning: u / Delta in the elastic stage, eq: '35'}
  K2e: {latex: 'K_2^e', unit: '1', meaning: v / Delta in the elastic stage, eq: '35'}
  Delta_b: {latex: '\Delta_b', unit: m, meaning: Delta at breakage, eq: '36'}
  u_b: {latex: 'u_b', unit: m, meaning: u at breakage, eq: '36'}
  v_b: {latex: 'v_b', unit: m, meaning: v at breakage, eq: '37'}
  theta: {latex: '\theta', unit: '1', meaning: 'rotation at breakage in (38)-(40): discs 4 and 1 clockwise, disc 3 counter-clockwise', eq: '38'}
  theta_b: {latex: '\theta_b', unit: '1', meaning: theta from the energy balance, eq: '41'}
  omega1: {latex: '\omega_1', unit: '1', meaning: rotation of disc 1, eq: '38'}
  omega2: {latex: '\omega_2', unit: '1', meaning: rotation of disc 2, eq: '38'}
  omega3: {latex: '\omega_3', unit: '1', meaning: rotation of disc 3, eq: '38'}
  omega4: {latex: '\omega_4', unit: '1', meaning: rotation of disc 4, eq: '38'}
  dw43: {latex: '(\Delta\omega)_{4-3}', unit: '1', meaning: relative rotation of contact 4-3, eq: '38'}
  dw31: {latex: '(\Delta\omega)_{3-1}', unit: '1', meaning: relative rotation of contact 3-1, eq: '38'}
  psi_before: {latex: '\psi^{before}', unit: N*m, meaning: free energy stored just before breakage, eq: '39'}
  psi_after: {latex: '\psi^{after}', unit: N*m, meaning: free energy stored just after breakage, eq: '40'}
  # --- Sec. 1 and Sec. 3: micropolar continuum ---
  V: {latex: 'V', unit: m**2, meaning: area of the Voronoi cell, eq: '11'}
  N: {latex: 'N', unit: '1', meaning: number of contacts per particle, eq: '56'}
  kn: {latex: 'k^n', unit: N/m, meaning: normal stiffness in (11) and (56), eq: '11'}
  kt: {latex: 'k^t', unit: N/m, meaning: tangential stiffness in (11), (12), (56), (57), eq: '11'}
  kr: {latex: 'k^r', unit: N/m, meaning: rolling stiffness in (12) and (57), eq: '12'}
  omega: {latex: '\omega', unit: '1', meaning: micro-rotation of the continuum, eq: '1'}
  eps1: {latex: '\varepsilon_1', unit: '1', meaning: strain along x (Sec. 3), eq: '44'}
  eps2: {latex: '\varepsilon_2', unit: '1', meaning: strain along y, eq: '45'}
  eps1_pn: {latex: '\varepsilon_1^{pn}', unit: '1', meaning: normal plastic strain along x, eq: '50'}
  eps2_pn: {latex: '\varepsilon_2^{pn}', unit: '1', meaning: normal plastic strain along y, eq: '51'}
  eps1_pt: {latex: '\varepsilon_1^{pt}', unit: '1', meaning: tangential plastic strain along x, eq: '48'}
  eps2_pt: {latex: '\varepsilon_2^{pt}', unit: '1', meaning: tangential plastic strain along y, eq: '48'}
  kappa1: {latex: '\kappa_1', unit: 1/m, meaning: curvature along x, eq: '46'}
  kappa2: {latex: '\kappa_2', unit: 1/m, meaning: curvature along y, eq: '46'}
  kappa1_p: {latex: '\kappa_1^p', unit: 1/m, meaning: plastic curvature along x, eq: '48'}
  kappa2_p: {latex: '\kappa_2^p', unit: 1/m, meaning: plastic curvature along y, eq: '48'}
  theta_c: {latex: '\theta', unit: '1', meaning: 'contact angle of Sec. 3 (from the y axis; the paper reuses the letter theta)', eq: '47'}
  theta43: {latex: '\theta_{4-3n}', unit: '1', meaning: contact angle of contact 4-3 seen from disc 3, eq: '51'}
  theta13: {latex: '\theta_{1-3n}', unit: '1', meaning: contact angle of contact 1-3 seen from disc 3, eq: '53'}
  du_en: {latex: '\Delta u^{en}', unit: m, meaning: elastic normal contact displacement, eq: '8'}
  du_et: {latex: '\Delta u^{et}', unit: m, meaning: elastic tangential contact displacement, eq: '9'}
  dw_e: {latex: '\Delta\omega^e', unit: '1', meaning: elastic relative rotation, eq: '10'}
  du_en43: {latex: '(\Delta u^{en})_{4-3}', unit: m, meaning: elastic normal displacement of contact 4-3, eq: '51'}
  du_et43: {latex: '(\Delta u^{et})_{4-3}', unit: m, meaning: elastic tangential displacement of contact 4-3, eq: '54'}
  du_et13: {latex: '(\Delta u^{et})_{1-3}', unit: m, meaning: elastic tangential displacement of contact 1-3, eq: '55'}
  dw_e4: {latex: '(\Delta\omega^e)_4', unit: '1', meaning: elastic relative rotation for disc 4, eq: '52'}
  dw_e1: {latex: '(\Delta\omega^e)_1', unit: '1', meaning: elastic relative rotation for disc 1, eq: '53'}
  fL: {latex: 'f^L(\Delta)', unit: N, meaning: lateral force on disc 3, eq: '50'}
  # --- added with the equation files: energy terms and differentials of Sec. 1 and Sec. 2.4 ---
  psi: {latex: '\psi', unit: N*m, meaning: 'free energy \psi(\varepsilon_{ij}, \kappa_i, \varepsilon_{ij}^p, \kappa_i^p) (Sec. 1); in Diff(psi, x)', eq: '5'}
  Phi: {latex: '\Phi(n)', unit: '1', meaning: 'contact density over the contact directions n (written inside Int(...)); N/(2 pi) when isotropic', eq: '11'}
  Dis: {latex: 'D', unit: N*m, meaning: 'dissipation D of (7) and (24) (code name Dis, since D(f, j) is the derivative)', eq: '24'}
  dW: {latex: 'dW', unit: N*m, meaning: increment of the work of the external force, eq: '24'}
  dpsi: {latex: 'd\psi', unit: N*m, meaning: increment of the free energy of the assembly, eq: '24'}
  dDelta: {latex: 'd\Delta', unit: m, meaning: differential of the prescribed displacement Delta, eq: '25'}
  du: {latex: 'du', unit: m, meaning: 'differential of u (27)-(33), a bare name; not the indexed field du(i) of (19)', eq: '27'}
  dv: {latex: 'dv', unit: m, meaning: differential of v (27)-(33), eq: '27'}
  dpsi43: {latex: 'd\psi^{(4-3)}', unit: N*m, meaning: free-energy increment stored at contact 4-3, eq: '26'}
  dpsi42: {latex: 'd\psi^{(4-2)}', unit: N*m, meaning: free-energy increment stored at contact 4-2, eq: '26'}
  dpsi32: {latex: 'd\psi^{(3-2)}', unit: N*m, meaning: free-energy increment stored at contact 3-2, eq: '26'}
  dpsi31: {latex: 'd\psi^{(3-1)}', unit: N*m, meaning: free-energy increment stored at contact 3-1, eq: '26'}
  dpsi21: {latex: 'd\psi^{(2-1)}', unit: N*m, meaning: free-energy increment stored at contact 2-1, eq: '26'}
  dpsi53: {latex: 'd\psi^{(5-3)}', unit: N*m, meaning: free-energy increment stored at contact 5-3, eq: '26'}
  dpsi62: {latex: 'd\psi^{(6-2)}', unit: N*m, meaning: free-energy increment stored at contact 6-2, eq: '26'}
