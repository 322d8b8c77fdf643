format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54444155584245479
  theta_minus: 0.20374834494590027
bezier:
  degree: 5
  coefficients:
    q31: [-1.3310841720089173, -2.788395674095721, -0.26299408327408108, -1.1926513127819962, 0.62235791322039435, -0.20151127760900531]
    q32: [-0.20151127760900531, -1.6873513813466354, 1.4999999982384116, -1.4999999997442859, -1.4999999960087926, -1.3310841720089173]
    q41: [1.2000012, 1.7507650740652538, 1.6865931602716433e-09, 1.7999999992996276, 0, 0.4372352127768861]
    q42: [0.4372352127768861, 1.1437271952110235, 1.7999999995655862, 1.7999999999790726, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999961
  step_height: 0.20000000000000001
  step_duration: 748189.90078835585
  speed: 6.6827953634920427e-07
  max_abs_torque: 75.053906975971728
  min_normal_force_mg: 0.71767461699354174
  max_friction_ratio: 0.50152718626382398
  swing_clearance_mid: 0.23199503388930265
  cost_of_transport: 0.91815703539350269
  torque_cost: 5661013526.815506
  zero_dynamics_eigenvalue: 0.35949437698131759
  impact_friction_ratio: 0.16470734239514018
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18348
  max_constraint_violation: 0.734788
  feasible: false
  evaluations: 378
  seconds: 0.171255
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -0.734788
  constraint.eigenvalue: -0.540506
  constraint.phase_velocity: 0.565745
  constraint.torque_q31: -0.0185118
  constraint.torque_q32: -0.637101
  constraint.torque_q41: -0.512792
  constraint.torque_q42: -0.977758
  constraint.normal_force: -0.325076
  constraint.friction+: 0.121675
  constraint.friction-: 0.000549832
  constraint.torso: 0.155307
  constraint.contact_pull: 0.305427
  constraint.reach: 0.00428652
  constraint.clearance: 0.107798
  constraint.corner_current_back: -3.82808
  constraint.corner_target_near: -2.25019
  constraint.clearance_mid: -3.6399
  constraint.swing_descent: -25.0657
  constraint.touchdown_forward: -11.7197
  constraint.impact_friction+: -0.330835
  constraint.impact_friction-: -0.65587
  constraint.liftoff: -0.144545
  constraint.speed_min: -0.00146999
