uncertainty: {contact: {time_constant: {min: 0.0008, max: 0.02}}}
