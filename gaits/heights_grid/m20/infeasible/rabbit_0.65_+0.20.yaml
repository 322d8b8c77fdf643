format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.6588078698328842
  theta_minus: 0.26195529652124722
bezier:
  degree: 5
  coefficients:
    q31: [-1.4429065391214386, -2.095560088665219, -1.0836270709625724, 0.13398699666241382, -0.44689140813888828, -0.11899562662296509]
    q32: [-0.11899562662296509, 0.20037956637964277, 0.34682336731604507, -1.4999999998708899, -1.4999999999922322, -1.4429065391214386]
    q41: [0.88118162240175857, 1.5979105312097093, 0, 0, 0.87588045703916906, 0.074886130113074226]
    q42: [0.074886130113074226, -1.0700602361836999, 1.8, 1.8, 1.3184275754546571, 0.88118162240175857]
properties:
  dtheta_plus: 0
  step_length: 0.65000000000000013
  step_height: 0.20000000000000001
  step_duration: 920763.16635413107
  speed: 7.059361448761583e-07
  max_abs_torque: 87.289396362746132
  min_normal_force_mg: 1.159367672163427
  max_friction_ratio: 0.44270799914755743
  swing_clearance_mid: 0.13943004055316793
  cost_of_transport: 0.59186226035723799
  torque_cost: 4117600182.4587293
  zero_dynamics_eigenvalue: 0.42434340498089174
  impact_friction_ratio: 0.44725902266951617
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.14444e+08
  max_constraint_violation: 10.9667
  feasible: false
  evaluations: 1307
  seconds: 0.234729
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.749431
  constraint.eigenvalue: -0.475657
  constraint.phase_velocity: 10.9667
  constraint.torque_q31: 0.0229482
  constraint.torque_q32: -0.782767
  constraint.torque_q41: -0.228129
  constraint.torque_q42: -0.921937
  constraint.normal_force: -0.877786
  constraint.friction+: -0.314008
  constraint.friction-: 0.33525
  constraint.torso: 3.83183e-05
  constraint.reach: -0.4
  constraint.clearance: 0.208264
  constraint.corner_current_back: -2.96522
  constraint.corner_target_near: 0.00571574
  constraint.clearance_mid: -1.7886
  constraint.swing_descent: -5.93456
  constraint.impact_friction+: -0.864711
  constraint.impact_friction-: -0.0481449
  constraint.liftoff: -0.055035
  constraint.speed_min: 0.999993
