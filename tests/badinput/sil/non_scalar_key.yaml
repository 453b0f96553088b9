duration: 2
? [a, b]
: 1
