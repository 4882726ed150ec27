# Parameter values of Sec. 4 exactly as printed (order, values and units as in the print; nothing corrected).
# Source sentence: "本文的参数取值方法是参考已有的离散元模拟结果和理论分析模型^[10, 12-13]进行取值, 采用了以下参数: ..."
printed:
  - {symbol: R, latex: 'R = 1.14 \times 10^{-3} \text{ m}', value: 1.14e-3, unit: 'm', where: 'Sec. 4, sentence on parameters'}
  - {symbol: mu_m, latex: '\mu^{\text{m}} = 0.55', value: 0.55, unit: '', where: 'Sec. 4, sentence on parameters',
     note: 'mu^m is printed twice (0.55 here, 0.02 below); mu^L sigma^L and k^L get no value in the print.'}
  - {symbol: C_N, latex: 'C_{\text{N}} = 3.58 \text{ N}', value: 3.58, unit: 'N', where: 'Sec. 4, sentence on parameters'}
  - {symbol: C_S, latex: 'C_{\text{S}} = 0.7756 \text{ N}', value: 0.7756, unit: 'N', where: 'Sec. 4, sentence on parameters'}
  - {symbol: mu_s, latex: '\mu^{\text{s}} = 0.7', value: 0.7, unit: '', where: 'Sec. 4, sentence on parameters'}
  - {symbol: mu_m, latex: '\mu^{\text{m}} = 0.02', value: 0.02, unit: '', where: 'Sec. 4, sentence on parameters',
     note: 'second printed value of mu^m'}
  - {symbol: M_C, latex: 'M_{\text{C}} = 0.00585 \text{ N/m}', value: 0.00585, unit: 'N/m', where: 'Sec. 4, sentence on parameters',
     note: 'printed unit N/m; a moment strength (16) has the unit N*m'}
  - {symbol: k1m, relation: 'alpha*k2s', latex: 'k_1^{\text{m}} = \alpha k_2^{\text{s}}', where: 'Sec. 4, sentence on parameters'}
  - {symbol: k1n, relation: 'alpha*k2n', latex: 'k_1^{\text{n}} = \alpha k_2^{\text{n}}', where: 'Sec. 4, sentence on parameters'}
  - {symbol: k2n, relation: 'beta*k2s', latex: 'k_2^{\text{n}} = \beta k_2^{\text{s}}', where: 'Sec. 4, sentence on parameters'}
  - {symbol: k2m, relation: 'k2s', latex: 'k_2^{\text{m}} = k_2^{\text{s}}', where: 'Sec. 4, sentence on parameters'}
  - {symbol: k1s, relation: 'alpha*k2s', latex: 'k_1^{\text{s}} = \alpha k_2^{\text{s}}', where: 'Sec. 4, sentence on parameters'}

# The parameter sets of the figures, each in the printed order.
figure_sets:
  fig5:
    where: 'Fig. 5 (Sec. 4, sentence on Fig. 5)'
    alpha: {value: 3, unit: '', latex: '\alpha = 3'}
    beta: {value: 2, unit: '', latex: '\beta = 2'}
    k2s: {value: 5.25e+5, unit: 'N/m', latex: 'k_2^{\text{s}} = 5.25 \times 10^5 \text{ N/m}'}
  fig6:
    where: 'Fig. 6 (Sec. 4, sentence on Figs. 6 and 7)'
    k2s: {value: 5.25e+4, unit: 'N/m', latex: 'k_2^{\text{s}} = 5.25 \times 10^4 \text{ N/m}'}
    beta: {value: 2, unit: '', latex: '\beta = 2'}
    alpha: {value: [1.5, 3], unit: '', latex: '\alpha = 1.5, 3'}
  fig7:
    where: 'Fig. 7 (Sec. 4, sentence on Figs. 6 and 7)'
    k2s: {value: 5.25e+4, unit: 'N/m', latex: 'k_2^{\text{s}} = 5.25 \times 10^4 \text{ N/m}'}
    alpha: {value: 3, unit: '', latex: '\alpha = 3'}
    beta: {value: [0.6, 2], unit: '', latex: '\beta = 0.6, 2'}

# The 14 parameters of the sentence "以上建立的微观力学模型中有如下参数需要确定", in the printed order
# (mu^L sigma^L printed as one parameter: muL_sigmaL).
listed_parameters: [R, k1s, k1n, k1m, k2s, k2n, k2m, kL, mu_s, muL_sigmaL, mu_m, C_N, C_S, M_C]

# Listed above but given no value anywhere in the print.
not_printed: [kL, muL_sigmaL]
