# Testable statements of Sec. 2.4 and Sec. 4, as printed (Chinese) with our English reading.
# `test` names the evaluation in grainbreak.claims; nothing here is executed.
claims:
  - id: C1-no-rotation
    section: "2.4 (1)"
    printed: "由图2颗粒集合体的几何形状 (关于 y 轴对称) 和边界条件可知, 在加载过程中颗粒都不会发生转动, 所以有 ω1 = ω4 = ω2 = ω3 = 0"
    reading: "By the symmetry of the assembly and the boundary conditions, no disc rotates during the elastic stage."
    test: no_rotation
  - id: C2-tension-2-3
    section: "2.4 (2)"
    printed: "颗粒 2 和 3 之间接触点仅产生法向拉应力"
    reading: "The 2-3 contact carries only a tensile normal force."
    test: tension_2_3
  - id: C3-compression-4-3
    section: "2.4 (2)"
    printed: "颗粒 4 与 3、颗粒 4 与 2 之间产生法向压应力, 且存在大小相等的切向力"
    reading: "The 4-3 and 4-2 contacts carry compressive normal forces and shear forces of equal magnitude."
    test: compression_4_3
  - id: C4-fig5-drop
    section: "4 (Fig. 5)"
    printed: "计算结果可以较好地模拟出颗粒破碎前随着位移增加力 F 逐渐增加及颗粒破碎时的应力跌落现象"
    reading: "F increases with the displacement before breakage and drops at breakage."
    test: fig5_drop
  - id: C5-alpha-peak
    section: "4 (Fig. 6)"
    printed: "随着 α 的增大, 颗粒破碎前的峰值应力逐渐增大"
    reading: "A larger alpha gives a higher peak stress before breakage."
    test: alpha_peak
  - id: C6-alpha-strain
    section: "4 (Fig. 6)"
    printed: "破碎发生时的应变也增大"
    reading: "A larger alpha gives a larger strain at breakage."
    test: alpha_strain
  - id: C7-alpha-drop
    section: "4 (Fig. 6)"
    printed: "颗粒破碎时的应力跌落值也增大"
    reading: "A larger alpha gives a larger stress drop at breakage."
    test: alpha_drop
  - id: C8-alpha-contraction
    section: "4 (Fig. 6)"
    printed: "体积收缩也更大"
    reading: "A larger alpha gives more volumetric contraction."
    test: alpha_contraction
  - id: C9-beta-peak
    section: "4 (Fig. 7)"
    printed: "随着 β 的增大, 颗粒破碎前的峰值应力也逐渐增大"
    reading: "A larger beta gives a higher peak stress before breakage."
    test: beta_peak
  - id: C10-beta-drop
    section: "4 (Fig. 7)"
    printed: "颗粒破碎时的应力跌落值也增大"
    reading: "A larger beta gives a larger stress drop at breakage."
    test: beta_drop
  - id: C11-beta-contraction
    section: "4 (Fig. 7)"
    printed: "而体积收缩也变小"
    reading: "A larger beta gives less volumetric contraction."
    test: beta_contraction
