format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.465435466442644
  theta_minus: 0.17202783568083116
bezier:
  degree: 5
  coefficients:
    q31: [-1.1199850511155687, -2.3767133822814905, -0.49778270924367113, 0.45966251980553435, 0.66795895506926573, -0.14944589036612696]
    q32: [-0.14944589036612696, -1.5575254422168738, -0.017512005513206846, -1.3357956141105478, -1.5, -1.1199850511155687]
    q41: [1.0014015038239159, 1.2112558281408732, 2.0480592202241714e-10, 0.40504364793857855, 3.8016191256244799e-11, 0.33524978657198273]
    q42: [0.33524978657198273, 0.83316203959790336, 1.7999999999943226, 1.799999999911774, 1.7999999999298246, 1.0014015038239159]
properties:
  dtheta_plus: 0.40880665894409068
  step_length: 0.44999999999999979
  step_height: 0.14999999999999999
  step_duration: 66934.358289037016
  speed: 6.7230046197918654e-06
  max_abs_torque: 409504332.15003335
  min_normal_force_mg: -1280149.811007651
  max_friction_ratio: 37.693169540476163
  swing_clearance_mid: 0.22223568946246913
  cost_of_transport: 470420.51010768273
  torque_cost: 289044977533222.69
  zero_dynamics_eigenvalue: 800689.32298149634
  impact_friction_ratio: 0.21448608933735072
  liftoff_velocity: 0.1703054105898065
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.69445e+18
  max_constraint_violation: 8.00566e+15
  feasible: false
  evaluations: 2160
  seconds: 0.600284
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -224860
  constraint.eigenvalue: 800688
  constraint.phase_velocity: 9.30574e+09
  constraint.torque_q31: 8.00566e+15
  constraint.torque_q32: 2.23692e+15
  constraint.torque_q41: 1.07635e+15
  constraint.torque_q42: 4.62502e+13
  constraint.normal_force: 5.94666e+07
  constraint.friction+: 3.03564e+06
  constraint.friction-: 7.10756e+07
  constraint.torso: 0.0925335
  constraint.clearance: 0.0814941
  constraint.corner_current_back: -4.06379
  constraint.corner_target_near: -4.75858
  constraint.clearance_mid: -3.44471
  constraint.swing_descent: -31.5538
  constraint.impact_friction+: -0.279165
  constraint.impact_friction-: -0.698598
  constraint.liftoff: -0.274271
  constraint.speed_min: 0.999997
