format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34939581065325664
  theta_minus: 0.3529061637056165
bezier:
  degree: 5
  coefficients:
    q31: [-0.62452363023708957, -0.93305544571034371, -0.31628499751291284, 0.37923738731574508, 0.024937000249841471, 0.12201114240675276]
    q32: [0.12201114240675276, -0.049634611056149691, -0.20980963002574385, -0.68385147372932464, -0.68339322511369149, -0.62452363023708957]
    q41: [0.10235208090240026, 0.53764709896439677, 9.8086415292047979e-19, 0, 7.7545866321131196e-18, 0.013886484332462002]
    q42: [0.013886484332462002, 0.13692566734377398, 1.57864046170901, 1.4005091658442066, 0.013745587700248715, 0.10235208090240026]
properties:
  dtheta_plus: 0.81203930733532781
  step_length: 0.54999999999999993
  step_duration: 1.3039581156989071
  speed: 0.42179268902759659
  max_abs_torque: 43.01953968771744
  min_normal_force_mg: 0.85621213182289491
  max_friction_ratio: 0.4999999759361069
  swing_clearance_mid: 0.098987562779559279
  cost_of_transport: 0.12538295686646106
  torque_cost: 940.11533194228764
  zero_dynamics_eigenvalue: 0.60365953785909743
  impact_friction_ratio: 0.29104102605032928
  liftoff_velocity: 0.36933621990629739
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 940.112
  max_constraint_violation: 3.36597e-06
  feasible: true
  evaluations: 3077
  seconds: 0.803026
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.997e-06
  constraint.eigenvalue: -0.29634
  constraint.phase_velocity: -1.16664
  constraint.torque_q31: -0.917747
  constraint.torque_q32: -0.99384
  constraint.torque_q41: -0.988489
  constraint.torque_q42: -0.978161
  constraint.normal_force: -0.656211
  constraint.friction+: 5.52703e-07
  constraint.friction-: -0.305234
  constraint.torso: -0.492895
  constraint.contact_pull: 3.36597e-06
  constraint.reach: -0.4
  constraint.clearance: 2.2588e-10
  constraint.clearance_mid: -0.979751
  constraint.swing_descent: -4.36485
  constraint.touchdown_forward: 2.40082e-10
  constraint.impact_friction+: -0.759527
  constraint.impact_friction-: -0.200634
  constraint.liftoff: -0.276337
  constraint.speed_min: -0.406011
