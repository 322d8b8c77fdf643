format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12892903638583714
  theta_minus: 0.40576552748322386
bezier:
  degree: 5
  coefficients:
    q31: [-0.10855288554187636, 0.086610024032107741, 0.0068135898268153784, 0.19700439391367339, 0.16098825270615238, 0.13980949917156402]
    q32: [0.13980949917156402, -0.005832280172198806, -0.60011737239500462, -0.68854652293703822, -0.38494072924614742, -0.10855288554187636]
    q41: [0.11469676728889654, -0.073513336404178412, 8.1335892082563411e-18, 9.2379861682167152e-18, 0.37955416680069376, 0.68736112560013796]
    q42: [0.68736112560013796, 1.1289971796256577, 1.8, 1.8, 0.94442700798304058, 0.11469676728889654]
properties:
  dtheta_plus: 0.84987932185913007
  step_length: 0.39999999999999986
  step_height: -0.10000000000000001
  step_duration: 0.60912312843433658
  speed: 0.65668168113751046
  max_abs_torque: 13.347875427851729
  min_normal_force_mg: 0.19134605980913075
  max_friction_ratio: 0.28911844402573011
  swing_clearance_mid: 0.22135564278195263
  cost_of_transport: 0.18716038657474091
  torque_cost: 106.66297273783863
  zero_dynamics_eigenvalue: 0.3614406425421412
  impact_friction_ratio: 0.20204194650121121
  liftoff_velocity: 0.74745539576365183
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.662
  max_constraint_violation: 7.37011e-06
  feasible: true
  evaluations: 748
  seconds: 0.181173
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -7.37011e-06
  constraint.eigenvalue: -0.538559
  constraint.phase_velocity: -8.26516
  constraint.torque_q31: -0.998754
  constraint.torque_q32: -0.994503
  constraint.torque_q41: -0.992082
  constraint.torque_q42: -0.993725
  constraint.normal_force: 3.88337e-06
  constraint.friction+: -0.0568131
  constraint.friction-: -0.139913
  constraint.torso: -0.870459
  constraint.clearance: -1.11782e-07
  constraint.corner_previous_front: -0.212981
  constraint.corner_current_front: -3.25653
  constraint.clearance_mid: -3.42711
  constraint.swing_descent: -5.72435
  constraint.impact_friction+: -0.688137
  constraint.impact_friction-: -0.292057
  constraint.liftoff: -0.406651
  constraint.speed_min: -1.18895
