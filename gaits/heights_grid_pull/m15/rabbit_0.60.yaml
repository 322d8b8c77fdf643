format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38303294282736611
  theta_minus: 0.38630370417066778
bezier:
  degree: 5
  coefficients:
    q31: [-0.7023249340799762, -1.2110413519721654, -0.16021878195327155, 0.31704715106200587, 0.020313540067146679, 0.11407844993764632]
    q32: [0.11407844993764632, -0.23464505056794027, 0.082541472183774764, -0.78174644687475214, -0.76996046963687625, -0.7023249340799762]
    q41: [0.10330728286749816, 0.63871399622743152, 1.5881867761018131e-20, 2.8057966377798699e-20, 3.1763735522036263e-20, 0.0091738088283208792]
    q42: [0.0091738088283208792, 0.17791293135903005, 1.7221729417216403, 1.141964104159743, 0.043145112111854116, 0.10330728286749816]
properties:
  dtheta_plus: 0.74003992172911981
  step_length: 0.59999999999999998
  step_duration: 1.421003156609699
  speed: 0.42223692270431701
  max_abs_torque: 58.469630948890611
  min_normal_force_mg: 0.94175667219512826
  max_friction_ratio: 0.49325712923448617
  swing_clearance_mid: 0.095732855605733247
  cost_of_transport: 0.17613537624642478
  torque_cost: 1584.7989616932744
  zero_dynamics_eigenvalue: 0.55463268961551637
  impact_friction_ratio: 0.32559787148896807
  liftoff_velocity: 0.36223914402236812
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1584.79
  max_constraint_violation: 3.71552e-06
  feasible: true
  evaluations: 2941
  seconds: 0.699819
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.45225e-06
  constraint.eigenvalue: -0.345367
  constraint.phase_velocity: -0.757372
  constraint.torque_q31: -0.84915
  constraint.torque_q32: -0.991704
  constraint.torque_q41: -0.991745
  constraint.torque_q42: -0.989796
  constraint.normal_force: -0.741756
  constraint.friction+: -0.00634966
  constraint.friction-: -0.342757
  constraint.torso: -0.358384
  constraint.contact_pull: 3.71552e-06
  constraint.reach: -0.4
  constraint.clearance: -3.71669e-08
  constraint.clearance_mid: -0.914657
  constraint.swing_descent: -4.91379
  constraint.touchdown_forward: 3.05627e-08
  constraint.impact_friction+: -0.785034
  constraint.impact_friction-: -0.165833
  constraint.liftoff: -0.256579
  constraint.speed_min: -0.407505
