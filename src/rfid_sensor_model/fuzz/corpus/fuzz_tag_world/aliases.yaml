# world
frame: map
tags: [{epc: &e AB, position: &p [0, 0, 0]}, {epc: *e, position: *p}]
