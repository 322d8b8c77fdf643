format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16149170370012025
  theta_minus: 0.35340988713984633
bezier:
  degree: 5
  coefficients:
    q31: [-0.15915542146949285, 0.053057136766116897, 0.14244813475130591, 0.15216754460880397, 0.26624888028438592, 0.24780112675033727]
    q32: [0.24780112675033727, 0.13142544275686616, -0.25630719300171761, -0.75169558880282528, -0.4236545705335365, -0.15915542146949285]
    q41: [0.16715910511666543, -0.034778167068662741, 0, 1.9031242138028027e-17, 0.092321926933760803, 0.38304919035693841]
    q42: [0.38304919035693841, 0.79628221579121239, 1.8, 1.8, 0.94707857318705602, 0.16715910511666543]
properties:
  dtheta_plus: 0.98965301161697483
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.6007509678563282
  speed: 0.66583330098880755
  max_abs_torque: 7.4607973786164941
  min_normal_force_mg: 0.20000045114159093
  max_friction_ratio: 0.50004009692714702
  swing_clearance_mid: 0.21312081188707552
  cost_of_transport: 0.10833880006886205
  torque_cost: 51.975366599440854
  zero_dynamics_eigenvalue: 0.47720349598322842
  impact_friction_ratio: 0.315091260065401
  liftoff_velocity: 0.68864789557235229
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 51.9754
  max_constraint_violation: 7.9832e-06
  feasible: true
  evaluations: 731
  seconds: 0.173641
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 4.82951e-07
  constraint.eigenvalue: -0.422797
  constraint.phase_velocity: -9.32323
  constraint.torque_q31: -0.998198
  constraint.torque_q32: -0.997798
  constraint.torque_q41: -0.999204
  constraint.torque_q42: -0.997533
  constraint.normal_force: -6.9917e-07
  constraint.friction+: 7.9832e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.851726
  constraint.clearance: 7.02833e-07
  constraint.corner_previous_front: -0.535081
  constraint.corner_current_front: -2.90518
  constraint.clearance_mid: -3.26242
  constraint.swing_descent: -4.37142
  constraint.impact_friction+: -0.777413
  constraint.impact_friction-: -0.176361
  constraint.liftoff: -0.432722
  constraint.speed_min: -1.21944
