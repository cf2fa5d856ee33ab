B1
State size
4
Marker states:
0 2
3
Vocal states:

Transitions:
0 2 1
0 8 1
1 2 2
1 3 0
1 3 2
2 3 1
3 3 2
