format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23401314913673674
  theta_minus: 0.27415926365910864
bezier:
  degree: 5
  coefficients:
    q31: [-0.48701046524385494, -0.3285123956861854, -0.18567038025552896, 0.10961556953600958, 0.039395984814367728, 0.13890841773807816]
    q32: [0.13890841773807816, 0.15601059379255258, 0.021130454530710555, -0.68936942900975828, -0.79544435956974024, -0.48701046524385494]
    q41: [0.29419717503595993, 0.15779059882926566, 1.2569336609499719e-17, 0, 0, 0.058704234663784494]
    q42: [0.058704234663784494, 0.17245580650624887, 0.59687228162923023, 1.7999999999999987, 1.1119977417929865, 0.29419717503595993]
properties:
  dtheta_plus: 0.94529175939732613
  step_length: 0.40000000000000002
  step_duration: 0.83301578498547801
  speed: 0.48018297757343603
  max_abs_torque: 18.159526396913812
  min_normal_force_mg: 0.70506693215873428
  max_friction_ratio: 0.38509050304582998
  swing_clearance_mid: 0.11106470216114067
  cost_of_transport: 0.11912333687239103
  torque_cost: 148.62672584451522
  zero_dynamics_eigenvalue: 0.65469241015744573
  impact_friction_ratio: 0.41703764106573121
  liftoff_velocity: 0.42957052099558662
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.626
  max_constraint_violation: 3.02162e-06
  feasible: true
  evaluations: 735
  seconds: 0.110732
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.02162e-06
  constraint.eigenvalue: -0.245308
  constraint.phase_velocity: -3.47937
  constraint.torque_q31: -0.985344
  constraint.torque_q32: -0.989755
  constraint.torque_q41: -0.994603
  constraint.torque_q42: -0.997239
  constraint.normal_force: -0.505066
  constraint.friction+: -0.0810184
  constraint.friction-: -0.263401
  constraint.torso: -0.810418
  constraint.reach: -0.4
  constraint.clearance: -0.00199014
  constraint.clearance_mid: -1.22129
  constraint.swing_descent: -3.51353
  constraint.impact_friction+: -0.846385
  constraint.impact_friction-: -0.0765706
  constraint.liftoff: -0.341157
  constraint.speed_min: -0.60063
