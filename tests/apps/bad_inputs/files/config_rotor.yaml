rotor_inertia: maybe
