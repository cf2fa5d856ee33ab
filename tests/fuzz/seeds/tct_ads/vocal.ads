V
State size
2
Marker states:
0
Vocal states:
1 10
Transitions:
0 1 1
