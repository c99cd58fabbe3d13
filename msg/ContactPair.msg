# One colliding pair. kind: "self", "env" or "robot". Parts are named "robot/link",
# "attachment:NAME" or the obstacle's name.
string kind
string first
string second
