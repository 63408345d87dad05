sensor:
  camera: {fx: 300, fy: 300, cx: 160, cy: 120, width: 3e9, height: 240}
