format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20557852589724779
  theta_minus: 0.65671762424864799
bezier:
  degree: 5
  coefficients:
    q31: [-0.21451247607322993, 0.012879332701523805, 0.09716745067348416, 0.1669402199215142, 0.44933431857887723, 0.63124014284227314]
    q32: [0.63124014284227314, 0.47023299586228218, -0.1636787874599456, -0.87222057174408196, -0.67552291217980787, -0.21451247607322993]
    q41: [0.11996911987831882, -0.047754688379398724, 0, 0, 0.00207239361692494, 0.15305618233910417]
    q42: [0.15305618233910417, 0.65598177056289608, 1.799999999999998, 1.7999999999999998, 1.3542928345166989, 0.11996911987831882]
properties:
  dtheta_plus: 1.2340854928612119
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.67050187407989148
  speed: 0.96942309205619204
  max_abs_torque: 35.875437845263789
  min_normal_force_mg: 0.19999958805843818
  max_friction_ratio: 0.50004953900933746
  swing_clearance_mid: 0.23692826707445813
  cost_of_transport: 0.19161222825808846
  torque_cost: 124.03245526491496
  zero_dynamics_eigenvalue: 0.31942453797649306
  impact_friction_ratio: 0.28792844969729597
  liftoff_velocity: 0.73254279712052905
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 124.032
  max_constraint_violation: 9.96081e-06
  feasible: true
  evaluations: 613
  seconds: 0.0993235
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 6.74464e-07
  constraint.eigenvalue: -0.580575
  constraint.phase_velocity: -19.2146
  constraint.torque_q31: -0.992488
  constraint.torque_q32: -0.993496
  constraint.torque_q41: -0.999667
  constraint.torque_q42: -0.942798
  constraint.normal_force: 1.67128e-07
  constraint.friction+: 9.96081e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.896046
  constraint.reach: -0.4
  constraint.clearance: 8.48027e-07
  constraint.corner_previous_front: -0.150673
  constraint.corner_current_front: -3.72689
  constraint.clearance_mid: -3.73857
  constraint.swing_descent: -3.48318
  constraint.impact_friction+: -0.757168
  constraint.impact_friction-: -0.203792
  constraint.liftoff: -0.267482
  constraint.speed_min: -2.23141
