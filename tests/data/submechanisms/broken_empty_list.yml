submechanisms: []
