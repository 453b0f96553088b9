duration: 2
human:
  behaviour: leader
