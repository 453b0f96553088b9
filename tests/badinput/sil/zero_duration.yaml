duration: 0
