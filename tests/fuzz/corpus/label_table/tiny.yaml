name: tiny
static: [[40, 99]]
dynamic: [[252, 259]]
