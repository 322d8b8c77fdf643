format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094181567320705595
  theta_minus: 0.49999308731579323
bezier:
  degree: 5
  coefficients:
    q31: [-0.024436137953907394, 0.18064016704870775, 0.00032052519300786647, 0.32492025462503277, 0.12717860086942651, 0.074463499556865237]
    q32: [0.074463499556865237, -0.07805827141886415, -0.7516611898574076, -0.30655774106550426, -0.27639674979579787, -0.024436137953907394]
    q41: [0.1297266339835112, -0.18420374943845136, 0, 0.31807379539677738, 0.81710278174007578, 1.1202766682349636]
    q42: [1.1202766682349636, 1.4855996146540904, 1.8, 1.8, 1.0986138783215822, 0.1297266339835112]
properties:
  dtheta_plus: 0.62549872204971102
  step_length: 0.40000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.7047690006133619
  speed: 0.56756185310630747
  max_abs_torque: 30.939694001013297
  min_normal_force_mg: 0.19999528617388718
  max_friction_ratio: 0.2465597673418469
  swing_clearance_mid: 0.2425567246980268
  cost_of_transport: 0.36053268577661129
  torque_cost: 310.38542851263583
  zero_dynamics_eigenvalue: 0.21656645356680562
  impact_friction_ratio: 0.15853717172374096
  liftoff_velocity: 0.62074972562207331
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 310.385
  max_constraint_violation: 5.12297e-06
  feasible: true
  evaluations: 911
  seconds: 0.22293
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.86433e-06
  constraint.eigenvalue: -0.683434
  constraint.phase_velocity: -4.80678
  constraint.torque_q31: -0.99331
  constraint.torque_q32: -0.991732
  constraint.torque_q41: -0.988342
  constraint.torque_q42: -0.957455
  constraint.normal_force: 5.12297e-06
  constraint.friction+: -0.102179
  constraint.friction-: -0.0648467
  constraint.torso: -0.754097
  constraint.clearance: -1.12891e-06
  constraint.corner_previous_front: -0.112409
  constraint.corner_current_front: -3.63305
  constraint.clearance_mid: -3.85113
  constraint.swing_descent: -7.76931
  constraint.impact_friction+: -0.650414
  constraint.impact_friction-: -0.337251
  constraint.liftoff: -0.278688
