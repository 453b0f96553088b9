name: ''
duration: 2
