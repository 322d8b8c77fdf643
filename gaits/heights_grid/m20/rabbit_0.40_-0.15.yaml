format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1065339730069931
  theta_minus: 0.45482082062944051
bezier:
  degree: 5
  coefficients:
    q31: [-0.066797679401532167, 0.14948948809948953, -0.10869900451464885, 0.20304663316191493, 0.11438580681109844, 0.090175602846681163]
    q32: [0.090175602846681163, -0.034400500957731811, -0.91756656272209391, -0.56488670265959906, -0.35792292356760608, -0.066797679401532167]
    q41: [0.10929597291497936, -0.12501394343153438, 2.8957493867137273e-17, 0.18821594656747814, 0.61661581884453553, 0.91805899569141991]
    q42: [0.91805899569141991, 1.3123092001067047, 1.8, 1.8, 1.0275288936148261, 0.10929597291497936]
properties:
  dtheta_plus: 0.7622828383055289
  step_length: 0.39999999999999986
  step_height: -0.14999999999999999
  step_duration: 0.64187472372629517
  speed: 0.62317456228509438
  max_abs_torque: 21.669945184184392
  min_normal_force_mg: 0.19853451888517656
  max_friction_ratio: 0.25586683193191745
  swing_clearance_mid: 0.22493211100982224
  cost_of_transport: 0.29748818800289245
  torque_cost: 223.49718622293565
  zero_dynamics_eigenvalue: 0.2794549941943808
  impact_friction_ratio: 0.1593023953556664
  liftoff_velocity: 0.70879702412215884
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 223.497
  max_constraint_violation: 2.40702e-06
  feasible: true
  evaluations: 765
  seconds: 0.123379
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 2.3867e-07
  constraint.eigenvalue: -0.620545
  constraint.phase_velocity: -5.96232
  constraint.torque_q31: -0.996295
  constraint.torque_q32: -0.985868
  constraint.torque_q41: -0.989265
  constraint.torque_q42: -0.979129
  constraint.normal_force: 2.40702e-06
  constraint.friction+: -0.0874779
  constraint.friction-: -0.103135
  constraint.torso: -0.842693
  constraint.reach: -0.4
  constraint.clearance: 1.11306e-09
  constraint.corner_previous_front: -0.0810971
  constraint.corner_current_front: -3.70038
  constraint.clearance_mid: -3.49864
  constraint.swing_descent: -6.82354
  constraint.impact_friction+: -0.651093
  constraint.impact_friction-: -0.336455
  constraint.liftoff: -0.341496
  constraint.speed_min: -1.07725
