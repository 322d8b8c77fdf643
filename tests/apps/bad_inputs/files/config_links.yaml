uncertainty: {links: {mass: 0.9}}
