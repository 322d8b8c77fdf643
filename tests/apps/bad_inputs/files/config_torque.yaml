controller: {torque_limit: -150}
