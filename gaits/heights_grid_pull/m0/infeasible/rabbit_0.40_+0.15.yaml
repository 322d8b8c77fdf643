format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.45653544861039808
  theta_minus: 0.11383581730568657
bezier:
  degree: 5
  coefficients:
    q31: [-1.1915651229786197, -2.1058095998811246, -0.36431573405912021, -0.54954737362402106, 0.35384867162404243, -0.30510039589933013]
    q32: [-0.30510039589933013, -1.3928833133994583, -0.10123747392411513, -1.4999999999939522, -1.5, -1.1915651229786197]
    q41: [0.98741306069348322, 1.1531133938495814, 0, 0.45392829837439347, 0, 0.35522613836707351]
    q42: [0.35522613836707351, 0.85011945458568861, 1.8, 1.8, 1.7999999997073659, 0.98741306069348322]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.14999999999999999
  step_duration: 570371.26591608417
  speed: 7.0129760018249234e-07
  max_abs_torque: 35.654505721717506
  min_normal_force_mg: 0.70310607163126604
  max_friction_ratio: 0.32861685107448851
  swing_clearance_mid: 0.21303217617371079
  cost_of_transport: 0.52295569235779105
  torque_cost: 1486915911.1916022
  zero_dynamics_eigenvalue: 0.4601796186129295
  impact_friction_ratio: 0.13948560712560712
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.11044e+08
  max_constraint_violation: 7.18824
  feasible: false
  evaluations: 1618
  seconds: 0.439176
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.753169
  constraint.eigenvalue: -0.43982
  constraint.phase_velocity: 7.18824
  constraint.torque_q31: -0.658949
  constraint.torque_q32: -0.958203
  constraint.torque_q41: -0.880566
  constraint.torque_q42: -0.994965
  constraint.normal_force: -0.507697
  constraint.friction+: -0.361668
  constraint.friction-: -0.185043
  constraint.torso: 0.00249898
  constraint.contact_pull: 0.000704702
  constraint.reach: 0.000360362
  constraint.clearance: 0.106012
  constraint.corner_current_back: -4.49719
  constraint.corner_target_near: -2.4787
  constraint.clearance_mid: -3.26064
  constraint.swing_descent: -27.7462
  constraint.touchdown_forward: -14.0537
  constraint.impact_friction+: -0.357058
  constraint.impact_friction-: -0.633354
  constraint.liftoff: -0.308337
  constraint.speed_min: 0.999993
