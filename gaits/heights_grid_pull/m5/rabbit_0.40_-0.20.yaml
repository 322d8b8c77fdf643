format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13441533144950182
  theta_minus: 0.45967690681005824
bezier:
  degree: 5
  coefficients:
    q31: [0.21401422361767813, -0.38501143939039512, 0.34672394305839821, -0.081395198490673726, 0.66566260661953502, 0.25967690681005839]
    q32: [0.25967690681005839, -1.02259076065582, 0.69405555643673145, -0.88085781749052028, 0.24041801772820415, 0.21401422361767813]
    q41: [0.10314088986564011, -0.70775414410467596, 0.94099733373238259, 0.85988150240278938, 0.81261487340413219, 1.2]
    q42: [1.2, 1.7100341395023959, 0.28786421789727856, 1.8, 0.62933342014428795, 0.10314088986564011]
properties:
  dtheta_plus: 0.24537928394899222
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 1.2910155608648644
  speed: 0.30983360086847911
  max_abs_torque: 109.99086283708718
  min_normal_force_mg: 0.84476550086377067
  max_friction_ratio: 0.16847796790532324
  swing_clearance_mid: 0.063245925808271375
  cost_of_transport: 0.77406537354474603
  torque_cost: 8093.7447293469477
  zero_dynamics_eigenvalue: 0.45355818507320078
  impact_friction_ratio: 0.085236348735856352
  liftoff_velocity: 0.33179141978026805
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8093.74
  max_constraint_violation: 1.26059e-06
  feasible: true
  evaluations: 3128
  seconds: 0.761926
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 7.69415e-07
  constraint.eigenvalue: -0.446442
  constraint.phase_velocity: -8.41036e-06
  constraint.torque_q31: -0.468607
  constraint.torque_q32: -0.95027
  constraint.torque_q41: -0.466071
  constraint.torque_q42: -0.993274
  constraint.normal_force: -0.649453
  constraint.friction+: -0.337903
  constraint.friction-: -0.294732
  constraint.torso: -0.172723
  constraint.contact_pull: 1.26059e-06
  constraint.reach: -0.4
  constraint.clearance: 1.0863e-09
  constraint.corner_previous_front: -0.0673785
  constraint.corner_current_front: -1.21856
  constraint.clearance_mid: -0.264919
  constraint.swing_descent: -9.80845
  constraint.touchdown_forward: 8.9809e-10
  constraint.impact_friction+: -0.583122
  constraint.impact_friction-: -0.413265
  constraint.liftoff: -0.318418
  constraint.speed_min: -0.0327721
