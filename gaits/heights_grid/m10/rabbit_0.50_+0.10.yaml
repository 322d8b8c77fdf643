format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37148132652500154
  theta_minus: 0.30878616006227017
bezier:
  degree: 5
  coefficients:
    q31: [-1.1507966100936635, -1.7530596187005703, -0.88902340611266628, 0.65361611198113145, 0.27417973812781088, -0.052155820092502858]
    q32: [-0.052155820092502858, -0.63142693329405186, 0.81171889242635975, -1.0024706365815961, -1.5, -1.1507966100936635]
    q41: [0.96322447521045551, 1.2146107300030824, 4.079241190805256e-21, 0, 0, 0.12647786838267774]
    q42: [0.12647786838267774, 0.32480802320067037, 1.8, 0.77709649727165009, 1.8, 0.96322447521045551]
properties:
  dtheta_plus: 0.57826587670406615
  step_length: 0.50000000000000011
  step_height: 0.10000000000000001
  step_duration: 1.4356488779818029
  speed: 0.34827457302992282
  max_abs_torque: 105.00188122857735
  min_normal_force_mg: 0.92173033432927054
  max_friction_ratio: 0.38482690060898889
  swing_clearance_mid: 0.16937951607033538
  cost_of_transport: 0.56958921204963642
  torque_cost: 6026.6893481339293
  zero_dynamics_eigenvalue: 0.483654565524196
  impact_friction_ratio: 0.11145586003342517
  liftoff_velocity: 0.12132212510769949
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6026.69
  max_constraint_violation: 1.75232e-06
  feasible: true
  evaluations: 6001
  seconds: 0.97373
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -1.75232e-06
  constraint.eigenvalue: -0.416345
  constraint.phase_velocity: -0.999196
  constraint.torque_q31: -0.848619
  constraint.torque_q32: -0.811457
  constraint.torque_q41: -0.509981
  constraint.torque_q42: -0.973145
  constraint.normal_force: -0.72173
  constraint.friction+: -0.298208
  constraint.friction-: -0.195557
  constraint.torso: 4.16089e-12
  constraint.reach: -3.73035e-13
  constraint.clearance: -7.46903e-13
  constraint.corner_current_back: -2.57867
  constraint.corner_target_near: -2.37945
  constraint.clearance_mid: -2.38759
  constraint.swing_descent: -18.5103
  constraint.impact_friction+: -0.386153
  constraint.impact_friction-: -0.607693
  constraint.liftoff: -0.157611
  constraint.speed_min: -0.160965
