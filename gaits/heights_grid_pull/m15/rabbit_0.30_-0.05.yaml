format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17150281540904219
  theta_minus: 0.21931530179778197
bezier:
  degree: 5
  coefficients:
    q31: [-0.22959098737191677, -0.053576272566791344, -0.098545323927053036, 0.1755256383345199, -0.13179793823481648, -0.097586929554852847]
    q32: [-0.097586929554852847, -0.09457374617623647, -0.56141431078044324, -1.0211454191502969, -0.54513985092863615, -0.22959098737191677]
    q41: [0.16716639537790992, 0.013500231590329731, 0, 0, 0.50890801748115289, 0.68479451415743042]
    q42: [0.68479451415743042, 0.8535781526731665, 1.1348427745900715, 1.7999999999999992, 0.57112920286277846, 0.16716639537790992]
properties:
  dtheta_plus: 0.67650174439521193
  step_length: 0.29999999999999999
  step_height: -0.050000000000000003
  step_duration: 0.99998552408941466
  speed: 0.3000043428360421
  max_abs_torque: 46.835638904362249
  min_normal_force_mg: 1.0736812301712719
  max_friction_ratio: 0.32000684933115375
  swing_clearance_mid: 0.1312783693589723
  cost_of_transport: 0.36820877426668425
  torque_cost: 1593.811205971341
  zero_dynamics_eigenvalue: 0.57140029318170871
  impact_friction_ratio: 0.09536422181620155
  liftoff_velocity: 0.42148778130045783
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1593.81
  max_constraint_violation: 4.97705e-06
  feasible: true
  evaluations: 885
  seconds: 0.217276
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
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
  constraint.periodicity: 3.4181e-06
  constraint.eigenvalue: -0.3286
  constraint.phase_velocity: -0.417464
  constraint.torque_q31: -0.933954
  constraint.torque_q32: -0.96874
  constraint.torque_q41: -0.903651
  constraint.torque_q42: -0.993665
  constraint.normal_force: -0.874693
  constraint.friction+: -0.241085
  constraint.friction-: -0.512723
  constraint.torso: -0.954042
  constraint.contact_pull: 4.97705e-06
  constraint.reach: -0.4
  constraint.clearance: -3.48569e-07
  constraint.corner_previous_front: 7.15954e-08
  constraint.corner_current_front: -2.21802
  constraint.clearance_mid: -1.62557
  constraint.swing_descent: -6.50074
  constraint.touchdown_forward: 3.90689e-06
  constraint.impact_friction+: -0.592675
  constraint.impact_friction-: -0.402808
  constraint.liftoff: -0.384778
  constraint.speed_min: -2.39882e-07
