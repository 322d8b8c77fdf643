format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26182982140652694
  theta_minus: 0.44305213721750253
bezier:
  degree: 5
  coefficients:
    q31: [-0.090654523170481449, -0.033363563029898971, 0.066890115425940574, 0.23726832662702452, 0.50092240420799938, 0.61103835517568761]
    q32: [0.61103835517568761, 0.60400046687167641, -0.059641212721156481, -1.1871412828947452, -0.19473917821440209, -0.090654523170481449]
    q41: [0.019289787323872615, 0.062748381980589046, 1.5202621452703067e-15, 2.5339212963261049e-16, 3.5589005133263647e-15, 0.025667947879593506]
    q42: [0.025667947879593506, 0.14163550643082745, 0.97656126718020897, 1.7999999999998757, 0, 0.019289787323872615]
properties:
  dtheta_plus: 1.0168448660221354
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 1.1773218576164355
  speed: 0.46716197142004195
  max_abs_torque: 43.82981301638462
  min_normal_force_mg: 0.91581730441897713
  max_friction_ratio: 0.39198269858625157
  swing_clearance_mid: 0.075315316497166718
  cost_of_transport: 0.19019283120566885
  torque_cost: 843.36024625205323
  zero_dynamics_eigenvalue: 0.5782562095604562
  impact_friction_ratio: 0.2402983284015103
  liftoff_velocity: 0.49253349877224217
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 843.361
  max_constraint_violation: 2.03586e-06
  feasible: true
  evaluations: 666
  seconds: 0.162069
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 5.14739e-07
  constraint.eigenvalue: -0.321744
  constraint.phase_velocity: -1.05509
  constraint.torque_q31: -0.91462
  constraint.torque_q32: -0.963785
  constraint.torque_q41: -0.974697
  constraint.torque_q42: -0.989232
  constraint.normal_force: -0.715817
  constraint.friction+: -0.109025
  constraint.friction-: -0.353018
  constraint.torso: -0.696132
  constraint.contact_pull: 2.03586e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0275877
  constraint.corner_previous_front: 1.04545e-07
  constraint.corner_current_front: -1.10966
  constraint.clearance_mid: -0.506306
  constraint.swing_descent: -4.36791
  constraint.touchdown_forward: -1.51463e-09
  constraint.impact_friction+: -0.719808
  constraint.impact_friction-: -0.252514
  constraint.liftoff: -0.333853
  constraint.speed_min: -0.5572
