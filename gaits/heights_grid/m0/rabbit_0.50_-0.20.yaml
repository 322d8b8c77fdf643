format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1044929968846711
  theta_minus: 0.61265105782217666
bezier:
  degree: 5
  coefficients:
    q31: [-0.0046041224275023829, 0.21973977506940306, 0.22534876899681947, 0.41020253652594646, 0.33579231029955786, 0.35653487233332748]
    q32: [0.35653487233332748, 0.31354480959639563, -0.26431037795605339, -0.29691786809248272, -0.26430684122231918, -0.0046041224275023829]
    q41: [0.16167521755876896, -0.047029242083183403, 4.6411211581108862e-17, 0.29007115334407463, 0.64448971253946452, 0.87368533745080479]
    q42: [0.87368533745080479, 1.1165813902178896, 1.8, 1.7999999999999998, 1.1572229684047486, 0.16167521755876896]
properties:
  dtheta_plus: 1.0368571407434191
  step_length: 0.5
  step_height: -0.20000000000000001
  step_duration: 0.58422946973471546
  speed: 0.85582810505440265
  max_abs_torque: 32.624606228532976
  min_normal_force_mg: 0.19915074532823951
  max_friction_ratio: 0.30948728316025781
  swing_clearance_mid: 0.24560210426626253
  cost_of_transport: 0.24079356554679643
  torque_cost: 194.27240505876571
  zero_dynamics_eigenvalue: 0.26324996137755774
  impact_friction_ratio: 0.22323964112229694
  liftoff_velocity: 0.68485365717530633
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 194.272
  max_constraint_violation: 7.31037e-06
  feasible: true
  evaluations: 596
  seconds: 0.097369
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -7.31037e-06
  constraint.eigenvalue: -0.63675
  constraint.phase_velocity: -16.6848
  constraint.torque_q31: -0.995411
  constraint.torque_q32: -0.992206
  constraint.torque_q41: -0.992664
  constraint.torque_q42: -0.952695
  constraint.normal_force: 7.25834e-06
  constraint.friction+: -0.0602482
  constraint.friction-: -0.106423
  constraint.torso: -0.687842
  constraint.reach: -0.4
  constraint.clearance: -1.31545e-07
  constraint.corner_previous_front: -0.0475088
  constraint.corner_current_front: -3.57719
  constraint.clearance_mid: -3.91204
  constraint.swing_descent: -6.27688
  constraint.impact_friction+: -0.705865
  constraint.impact_friction-: -0.270112
  constraint.liftoff: -0.256943
  constraint.speed_min: -1.85277
