format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23402436393126658
  theta_minus: 0.27414714453188821
bezier:
  degree: 5
  coefficients:
    q31: [-0.48703237079499195, -0.32853448181696343, -0.18564150606585575, 0.10949648527088718, 0.039328771393861636, 0.13881591006989377]
    q32: [0.13881591006989377, 0.15589161896677606, 0.021195581160252722, -0.68961268957628785, -0.79543111314179493, -0.48703237079499195]
    q41: [0.29412924443766603, 0.15774748591513305, 2.4571389031519815e-17, 3.1191258987272026e-17, 4.7081479340183033e-20, 0.058775699634204086]
    q42: [0.058775699634204086, 0.17260733885622503, 0.59668490171027744, 1.8, 1.111704836190841, 0.29412924443766603]
properties:
  dtheta_plus: 0.94529120487203455
  step_length: 0.39999999999999997
  step_duration: 0.83305345552398835
  speed: 0.48016126377916657
  max_abs_torque: 18.162007235781758
  min_normal_force_mg: 0.70505434436315984
  max_friction_ratio: 0.3851266716562553
  swing_clearance_mid: 0.11103707095173609
  cost_of_transport: 0.11908477585155004
  torque_cost: 148.62671780887044
  zero_dynamics_eigenvalue: 0.65469515389807897
  impact_friction_ratio: 0.41699896601554354
  liftoff_velocity: 0.4295675828741784
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.626
  max_constraint_violation: 2.74677e-06
  feasible: true
  evaluations: 700
  seconds: 0.16339
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.74677e-06
  constraint.eigenvalue: -0.245305
  constraint.phase_velocity: -3.47829
  constraint.torque_q31: -0.98534
  constraint.torque_q32: -0.989762
  constraint.torque_q41: -0.994608
  constraint.torque_q42: -0.997248
  constraint.normal_force: -0.505053
  constraint.friction+: -0.0809915
  constraint.friction-: -0.263421
  constraint.torso: -0.81037
  constraint.clearance: -0.00198571
  constraint.clearance_mid: -1.22074
  constraint.swing_descent: -3.51235
  constraint.impact_friction+: -0.846361
  constraint.impact_friction-: -0.0766073
  constraint.liftoff: -0.341154
  constraint.speed_min: -0.600556
