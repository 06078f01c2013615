name: nothing
nodes: []
