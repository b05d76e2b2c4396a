, 10, 1], size: [4, 4, 2], top: rollable}
  t: {position: [2, 2], on: ground, face:oal: {positiontacles:
    - {type: box, center: [09, 10, 1], size: [4, 4, 2], top: rollable}
  t: {position: [2, 2], on: ground, face: [0, 4, 8]}
goal: {position18: [, 18, 1], on: ground}
