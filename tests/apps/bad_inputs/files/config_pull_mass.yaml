controller: {contact_pull_mass: -1}
