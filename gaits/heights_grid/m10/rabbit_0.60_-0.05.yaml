format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29872288385545148
  theta_minus: 0.47449053321072399
bezier:
  degree: 5
  coefficients:
    q31: [-0.48941114834452548, -0.39294236566160917, -0.023468150012637336, 0.055524704476347754, 0.15192745651694231, 0.36073277138998511]
    q32: [0.36073277138998511, 0.28759470403058718, 0.33629479981173183, -0.86721926351699197, -0.89071375231044292, -0.48941114834452548]
    q41: [0.17718336027540976, 0.11056751044795479, 3.635433645879935e-17, 0, 1.1951465479168727e-16, 0.023322354938739406]
    q42: [0.023322354938739406, 0.22469676589113682, 0.90734447618045566, 1.8, 1.2229938880495972, 0.17718336027540976]
properties:
  dtheta_plus: 1.0387220841287064
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 0.95829918268966918
  speed: 0.62610926820992718
  max_abs_torque: 21.818938487002086
  min_normal_force_mg: 0.59187419438305755
  max_friction_ratio: 0.5000109236573681
  swing_clearance_mid: 0.16008501955174023
  cost_of_transport: 0.14265417646753753
  torque_cost: 228.61849666688983
  zero_dynamics_eigenvalue: 0.45908823241857294
  impact_friction_ratio: 0.42042084980588151
  liftoff_velocity: 0.55655557542920076
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 228.619
  max_constraint_violation: 6.46346e-06
  feasible: true
  evaluations: 681
  seconds: 0.110258
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: 8.41242e-07
  constraint.eigenvalue: -0.440912
  constraint.phase_velocity: -5.48138
  constraint.torque_q31: -0.978842
  constraint.torque_q32: -0.991747
  constraint.torque_q41: -0.999138
  constraint.torque_q42: -0.988564
  constraint.normal_force: -0.391874
  constraint.friction+: 6.46346e-06
  constraint.friction-: -0.348708
  constraint.torso: -0.785657
  constraint.reach: -0.4
  constraint.clearance: 1.37205e-06
  constraint.corner_previous_front: -0.670735
  constraint.corner_current_front: -2.27994
  constraint.clearance_mid: -2.2017
  constraint.swing_descent: -2.10612
  constraint.impact_friction+: -0.848484
  constraint.impact_friction-: -0.0733595
  constraint.liftoff: -0.281638
  constraint.speed_min: -1.08703
