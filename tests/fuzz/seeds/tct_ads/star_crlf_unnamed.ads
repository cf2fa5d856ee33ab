State size
4
Marker states:
*
Vocal states:
Transitions:
0 1 3 # comment
3 2 0
