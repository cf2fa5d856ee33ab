EMPTY
State size
0
Marker states:
Vocal states:
Transitions:
