format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44726884993378702
  theta_minus: 0.0808361624522035
bezier:
  degree: 5
  coefficients:
    q31: [-0.99546661551955817, -1.6387639711015496, 0.1732916650851416, 0.23832727253024236, 0.75216620516772892, 0.06058784378865268]
    q32: [0.06058784378865268, -0.63399606071890346, 1.5, 0.43451241049451611, -1.5, -0.99546661551955817]
    q41: [1.2000012, 1.2742980382733282, 3.34885218784482e-13, 0, 0, 0.14410230615555908]
    q42: [0.14410230615555908, 0.28139891068720885, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.20000000000000001
  step_duration: 528105.01238598977
  speed: 6.6274697605821315e-07
  max_abs_torque: 100.5916109696031
  min_normal_force_mg: 0.32052890207206391
  max_friction_ratio: 0.6216445030237574
  swing_clearance_mid: 0.34053451674922264
  cost_of_transport: 1.7090953562998852
  torque_cost: 7209811422.7728748
  zero_dynamics_eigenvalue: 0.59676877063543299
  impact_friction_ratio: 0.40084562091470927
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.62635e+09
  max_constraint_violation: 160.366
  feasible: false
  evaluations: 629
  seconds: 0.178186
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.96084
  constraint.eigenvalue: -0.303231
  constraint.phase_velocity: 160.366
  constraint.torque_q31: -0.556762
  constraint.torque_q32: -0.802366
  constraint.torque_q41: -0.601459
  constraint.torque_q42: -0.982881
  constraint.normal_force: -0.121411
  constraint.friction+: -0.150797
  constraint.friction-: 0.0873471
  constraint.torso: -0.262824
  constraint.clearance: 0.265266
  constraint.corner_current_back: -4.73012
  constraint.corner_target_near: -1.8257
  constraint.clearance_mid: -5.81069
  constraint.swing_descent: -36.74
  constraint.impact_friction+: -0.0920357
  constraint.impact_friction-: -0.83617
  constraint.liftoff: -0.242326
  constraint.speed_min: 0.999998
