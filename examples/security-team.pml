// A security team. Two identical guard robots and an intruder share the four rooms of
// catch-the-thief.pml (a lab, a kitchen, a library and a lounge in a ring). The guards start in
// opposite rooms and close in from both sides; the intruder moves at half their speed. Catching
// is collaborative: a guard does `catch` and the intruder reacts to it. The two guards are copies
// of one another (the same abilities and speed), so the solver explores each arrangement of them
// once, whichever guard is where (docs/solver.md, "Symmetry reduction"). Written for this project
// after the Catch the Thief case study (Sect. 5.1 of the PuRSUE paper).

poi lab, kitchen, library, lounge

connect lab and kitchen distance 6
connect kitchen and library distance 4
connect library and lounge distance 6
connect lounge and lab distance 4

event catch: collaborative

agent guard1: controllable mobile 1 location lab can_do catch
agent guard2: controllable mobile 1 location library can_do catch
agent intruder: mobile 2 location kitchen reacts_to catch

objective: do catch
