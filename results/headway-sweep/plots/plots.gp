# Campaign 'headway-sweep': run `gnuplot plots.gp` in this folder.

set terminal pngcairo size 1000,638 noenhanced font "sans,10"
set output "energy.png"
reset
set multiplot title "Energy J1 + J2 against follower.depart [s]: headway-sweep"
set xlabel "follower.depart [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.877742946708464
unset title
plot "energy.dat" index 3 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", "energy.dat" index 1 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "bobyqa", "energy.dat" index 2 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#2ca02c" dashtype 3 pointtype 8 pointsize 1.2000000000000002 title "slsqp"
set origin 0,0.877742946708464
set size 1,0.07836990595611286
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", NaN with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "bobyqa", NaN with linespoints linewidth 1.5 linecolor rgb "#2ca02c" dashtype 3 pointtype 8 pointsize 1.2000000000000002 title "slsqp"
unset multiplot
unset output
set terminal svg size 1000,638 noenhanced font "sans,10" background "white"
set output "energy.svg"
reset
set multiplot title "Energy J1 + J2 against follower.depart [s]: headway-sweep"
set xlabel "follower.depart [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.877742946708464
unset title
plot "energy.dat" index 3 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", "energy.dat" index 1 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "bobyqa", "energy.dat" index 2 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#2ca02c" dashtype 3 pointtype 8 pointsize 1.2000000000000002 title "slsqp"
set origin 0,0.877742946708464
set size 1,0.07836990595611286
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", NaN with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "bobyqa", NaN with linespoints linewidth 1.5 linecolor rgb "#2ca02c" dashtype 3 pointtype 8 pointsize 1.2000000000000002 title "slsqp"
unset multiplot
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "convergence.png"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: headway-sweep"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-bobyqa.dat" using 1:2 with steps linewidth 1 linecolor 1 title "bobyqa", "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 2 title "cobyla", "convergence-slsqp.dat" using 1:2 with steps linewidth 1 linecolor 3 title "slsqp"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "convergence.svg"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: headway-sweep"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-bobyqa.dat" using 1:2 with steps linewidth 1 linecolor 1 title "bobyqa", "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 2 title "cobyla", "convergence-slsqp.dat" using 1:2 with steps linewidth 1 linecolor 3 title "slsqp"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-090c75342dcfe093-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 648, bobyqa, J1 + J2 = 10718.537 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-090c75342dcfe093-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 648, bobyqa, J1 + J2 = 10718.537 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-090c75342dcfe093-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 648, bobyqa, J1 + J2 = 10718.537 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,10.8 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,10.8 to 84,49.40105032379124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,49.40105032379124 to 132,92.76650264641715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,92.76650264641715 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,10.8 to 20,49.40105032379124 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,49.40105032379124 to 84,92.76650264641715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,92.76650264641715 to 132,121.77462517621827 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,121.77462517621827 to 144,130.8 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-090c75342dcfe093-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 648, bobyqa, J1 + J2 = 10718.537 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,10.8 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,10.8 to 84,49.40105032379124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,49.40105032379124 to 132,92.76650264641715 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,92.76650264641715 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,10.8 to 20,49.40105032379124 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,49.40105032379124 to 84,92.76650264641715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,92.76650264641715 to 132,121.77462517621827 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,121.77462517621827 to 144,130.8 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-d1eefd1df714c4f1-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 700, cobyla, J1 + J2 = 10506.413 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-d1eefd1df714c4f1-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 700, cobyla, J1 + J2 = 10506.413 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-d1eefd1df714c4f1-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 700, cobyla, J1 + J2 = 10506.413 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,11.666666666666666 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,11.666666666666666 to 84,50.47282850213362 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.47282850213362 to 132,93.70462150165217 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,93.70462150165217 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,11.666666666666666 to 20,50.47282850213362 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.47282850213362 to 84,93.70462150165217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,93.70462150165217 to 132,122.65627040161561 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,122.65627040161561 to 144,131.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-d1eefd1df714c4f1-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 700, cobyla, J1 + J2 = 10506.413 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,11.666666666666666 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,11.666666666666666 to 84,50.47282850213362 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.47282850213362 to 132,93.70462150165217 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,93.70462150165217 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,11.666666666666666 to 20,50.47282850213362 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.47282850213362 to 84,93.70462150165217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,93.70462150165217 to 132,122.65627040161561 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,122.65627040161561 to 144,131.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-d1eefd1df714c4f1-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-f5cf278ebdc40df3-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 800, cobyla, J1 + J2 = 10268.077 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-f5cf278ebdc40df3-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 800, cobyla, J1 + J2 = 10268.077 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-f5cf278ebdc40df3-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 800, cobyla, J1 + J2 = 10268.077 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,12.912430442903165 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.912430442903165 to 84,51.86269663006363 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,51.86269663006363 to 132,95.19215252912741 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,95.19215252912741 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,13.333333333333334 to 20,51.86269663006363 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,51.86269663006363 to 84,95.19215252912741 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,95.19215252912741 to 132,124.28521692272513 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,124.28521692272513 to 144,133.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-f5cf278ebdc40df3-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 800, cobyla, J1 + J2 = 10268.077 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,12.912430442903165 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.912430442903165 to 84,51.86269663006363 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,51.86269663006363 to 132,95.19215252912741 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,95.19215252912741 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,13.333333333333334 to 20,51.86269663006363 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,51.86269663006363 to 84,95.19215252912741 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,95.19215252912741 to 132,124.28521692272513 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,124.28521692272513 to 144,133.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-f5cf278ebdc40df3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-306c15797a79890d-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 900, cobyla, J1 + J2 = 10070.939 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-306c15797a79890d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-306c15797a79890d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-306c15797a79890d-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 900, cobyla, J1 + J2 = 10070.939 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-306c15797a79890d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-306c15797a79890d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-306c15797a79890d-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 900, cobyla, J1 + J2 = 10070.939 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.048065024582714 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.048065024582714 to 84,52.50819452872101 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,52.50819452872101 to 132,96.32654006302401 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,96.32654006302401 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,15 to 20,52.50819452872101 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,52.50819452872101 to 84,96.32654006302401 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,96.32654006302401 to 132,125.83982895813413 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,125.83982895813413 to 144,135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-306c15797a79890d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-306c15797a79890d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-306c15797a79890d-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 900, cobyla, J1 + J2 = 10070.939 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.048065024582714 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.048065024582714 to 84,52.50819452872101 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,52.50819452872101 to 132,96.32654006302401 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,96.32654006302401 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,15 to 20,52.50819452872101 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,52.50819452872101 to 84,96.32654006302401 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,96.32654006302401 to 132,125.83982895813413 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,125.83982895813413 to 144,135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-306c15797a79890d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-306c15797a79890d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-7db8ec336155e83b-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1000, bobyqa, J1 + J2 = 9883.04 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-7db8ec336155e83b-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1000, bobyqa, J1 + J2 = 9883.04 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-7db8ec336155e83b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1000, bobyqa, J1 + J2 = 9883.04 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.183858026740069 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.183858026740069 to 84,53.15010337237936 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,53.15010337237936 to 132,97.44395845187364 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,97.44395845187364 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,16.666666666666668 to 20,53.15010337237936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,53.15010337237936 to 84,97.44395845187364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,97.44395845187364 to 132,127.39068317959777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,127.39068317959777 to 144,136.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-7db8ec336155e83b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1000, bobyqa, J1 + J2 = 9883.04 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.183858026740069 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.183858026740069 to 84,53.15010337237936 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,53.15010337237936 to 132,97.44395845187364 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,97.44395845187364 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,16.666666666666668 to 20,53.15010337237936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,53.15010337237936 to 84,97.44395845187364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,97.44395845187364 to 132,127.39068317959777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,127.39068317959777 to 144,136.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-fcd65f0ff0f87143-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1200, cobyla, J1 + J2 = 9534.493 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-fcd65f0ff0f87143-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1200, cobyla, J1 + J2 = 9534.493 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-fcd65f0ff0f87143-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1200, cobyla, J1 + J2 = 9534.493 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.453970688549559 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.453970688549559 to 84,54.41537608170862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,54.41537608170862 to 132,99.6083607755573 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.6083607755573 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,54.41537608170862 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,54.41537608170862 to 84,99.6083607755573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.6083607755573 to 132,130.47695342550008 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,130.47695342550008 to 144,140 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-fcd65f0ff0f87143-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1200, cobyla, J1 + J2 = 9534.493 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.453970688549559 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.453970688549559 to 84,54.41537608170862 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,54.41537608170862 to 132,99.6083607755573 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.6083607755573 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,54.41537608170862 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,54.41537608170862 to 84,99.6083607755573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.6083607755573 to 132,130.47695342550008 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,130.47695342550008 to 144,140 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-fcd65f0ff0f87143-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-4747109c1739ded3-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1500, cobyla, J1 + J2 = 9079.911 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-4747109c1739ded3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-4747109c1739ded3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-4747109c1739ded3-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1500, cobyla, J1 + J2 = 9079.911 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-4747109c1739ded3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-4747109c1739ded3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-4747109c1739ded3-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1500, cobyla, J1 + J2 = 9079.911 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.846118640875426 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.846118640875426 to 84,56.228145181447914 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.228145181447914 to 132,102.57898986011536 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,102.57898986011536 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,25 to 20,56.228145181447914 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.228145181447914 to 84,102.57898986011536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,102.57898986011536 to 132,135.046366535205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,135.046366535205 to 144,145 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-4747109c1739ded3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-4747109c1739ded3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-4747109c1739ded3-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1500, cobyla, J1 + J2 = 9079.911 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,13.846118640875426 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.846118640875426 to 84,56.228145181447914 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.228145181447914 to 132,102.57898986011536 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,102.57898986011536 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,25 to 20,56.228145181447914 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.228145181447914 to 84,102.57898986011536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,102.57898986011536 to 132,135.046366535205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,135.046366535205 to 144,145 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-4747109c1739ded3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-4747109c1739ded3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-9698de80b840216b-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1800, cobyla, J1 + J2 = 8710.952 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-9698de80b840216b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-9698de80b840216b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-9698de80b840216b-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1800, cobyla, J1 + J2 = 8710.952 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-9698de80b840216b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-9698de80b840216b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-9698de80b840216b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1800, cobyla, J1 + J2 = 8710.952 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,14.209532358630263 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.209532358630263 to 84,57.88474087989277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,57.88474087989277 to 132,105.0359976603744 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.0359976603744 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,30 to 20,57.88474087989277 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,57.88474087989277 to 84,105.0359976603744 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.0359976603744 to 132,139.50445635756938 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,139.50445635756938 to 144,150 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-9698de80b840216b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-9698de80b840216b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-9698de80b840216b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1800, cobyla, J1 + J2 = 8710.952 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,14.209532358630263 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.209532358630263 to 84,57.88474087989277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,57.88474087989277 to 132,105.0359976603744 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.0359976603744 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,30 to 20,57.88474087989277 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,57.88474087989277 to 84,105.0359976603744 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.0359976603744 to 132,139.50445635756938 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,139.50445635756938 to 144,150 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-9698de80b840216b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-9698de80b840216b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-6fa68e8a1c61783b-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2100, cobyla, J1 + J2 = 8428.118 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-6fa68e8a1c61783b-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2100, cobyla, J1 + J2 = 8428.118 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-6fa68e8a1c61783b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2100, cobyla, J1 + J2 = 8428.118 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,14.60846659432256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.60846659432256 to 84,59.66485510658489 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.66485510658489 to 132,106.14704251960426 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.14704251960426 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,35 to 20,59.66485510658489 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.66485510658489 to 84,107.90375331630503 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,107.90375331630503 to 132,144.04856853164378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,144.04856853164378 to 144,155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-6fa68e8a1c61783b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2100, cobyla, J1 + J2 = 8428.118 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,14.60846659432256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.60846659432256 to 84,59.66485510658489 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.66485510658489 to 132,106.14704251960426 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.14704251960426 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,35 to 20,59.66485510658489 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.66485510658489 to 84,107.90375331630503 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,107.90375331630503 to 132,144.04856853164378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,144.04856853164378 to 144,155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-6fa68e8a1c61783b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-f3b4391255c509e3-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2400, cobyla, J1 + J2 = 8208.198 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-f3b4391255c509e3-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2400, cobyla, J1 + J2 = 8208.198 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-f3b4391255c509e3-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2400, cobyla, J1 + J2 = 8208.198 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,15.105968054667708 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.105968054667708 to 84,61.85654455633214 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.85654455633214 to 132,106.64357030864625 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64357030864625 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,40 to 20,61.85654455633214 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.85654455633214 to 84,111.5222374915155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,111.5222374915155 to 132,148.7524981577052 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.7524981577052 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-f3b4391255c509e3-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2400, cobyla, J1 + J2 = 8208.198 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,15.105968054667708 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.105968054667708 to 84,61.85654455633214 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.85654455633214 to 132,106.64357030864625 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64357030864625 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,40 to 20,61.85654455633214 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.85654455633214 to 84,111.5222374915155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,111.5222374915155 to 132,148.7524981577052 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.7524981577052 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-f3b4391255c509e3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-36be4f1407b0f137-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2700, cobyla, J1 + J2 = 8053.763 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-36be4f1407b0f137-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2700, cobyla, J1 + J2 = 8053.763 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-36be4f1407b0f137-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2700, cobyla, J1 + J2 = 8053.763 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,15.69966231618682 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.69966231618682 to 84,64.45720641401441 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,64.45720641401441 to 132,107.2220878819633 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.2220878819633 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,45 to 20,64.45720641401441 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,64.45720641401441 to 84,115.34250121387974 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,115.34250121387974 to 132,153.49927878562661 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,153.49927878562661 to 144,165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-36be4f1407b0f137-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2700, cobyla, J1 + J2 = 8053.763 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,15.69966231618682 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.69966231618682 to 84,64.45720641401441 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,64.45720641401441 to 132,107.2220878819633 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.2220878819633 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,45 to 20,64.45720641401441 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,64.45720641401441 to 84,115.34250121387974 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,115.34250121387974 to 132,153.49927878562661 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,153.49927878562661 to 144,165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-36be4f1407b0f137-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-bf2b172865187d27-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 3000, bobyqa, J1 + J2 = 7973.49 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-bf2b172865187d27-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 3000, bobyqa, J1 + J2 = 7973.49 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-bf2b172865187d27-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 3000, bobyqa, J1 + J2 = 7973.49 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,16.395937504191338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.395937504191338 to 84,67.4997469034831 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,67.4997469034831 to 132,107.88689713491613 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.88689713491613 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,50 to 20,67.4997469034831 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,67.4997469034831 to 84,119.38195955518098 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,119.38195955518098 to 132,158.2928702121753 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,158.2928702121753 to 144,170 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-bf2b172865187d27-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 3000, bobyqa, J1 + J2 = 7973.49 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,16.395937504191338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.395937504191338 to 84,67.4997469034831 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,67.4997469034831 to 132,107.88689713491613 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.88689713491613 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,50 to 20,67.4997469034831 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,67.4997469034831 to 84,119.38195955518098 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,119.38195955518098 to 132,158.2928702121753 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,158.2928702121753 to 144,170 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-bf2b172865187d27-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-e1ae1e52d504be93-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 3137, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-e1ae1e52d504be93-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 3137, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-e1ae1e52d504be93-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 3137, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,16.741398653906124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.741398653906124 to 84,69.01093633072203 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,69.01093633072203 to 132,108.21308958833397 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,108.21308958833397 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,52.28333333333333 to 20,69.02473198723945 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,69.02473198723945 to 84,121.29426966405536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,121.29426966405536 to 132,160.4964229216673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,160.4964229216673 to 144,172.28333333333333 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-e1ae1e52d504be93-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 3137, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,16.741398653906124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.741398653906124 to 84,69.01093633072203 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,69.01093633072203 to 132,108.21308958833397 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,108.21308958833397 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,52.28333333333333 to 20,69.02473198723945 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,69.02473198723945 to 84,121.29426966405536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,121.29426966405536 to 132,160.4964229216673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,160.4964229216673 to 144,172.28333333333333 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-e1ae1e52d504be93-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-cobyla-c6a6ebed1a2c14a3-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 3300, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-c6a6ebed1a2c14a3-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 3300, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-cobyla-c6a6ebed1a2c14a3-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 3300, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,16.741398653906124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.741398653906124 to 84,69.01093633072203 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,69.01093633072203 to 132,108.21308958833397 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,108.21308958833397 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,55 to 20,71.74139865390612 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,71.74139865390612 to 84,124.01093633072203 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,124.01093633072203 to 132,163.21308958833396 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,163.21308958833396 to 144,175 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-cobyla-c6a6ebed1a2c14a3-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 3300, cobyla, J1 + J2 = 7964.361 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:144]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 84, graph 0 to 84, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 132, graph 0 to 132, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 144, graph 0 to 144, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 20,16.741398653906124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.741398653906124 to 84,69.01093633072203 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,69.01093633072203 to 132,108.21308958833397 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,108.21308958833397 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,55 to 20,71.74139865390612 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,71.74139865390612 to 84,124.01093633072203 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,124.01093633072203 to 132,163.21308958833396 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,163.21308958833396 to 144,175 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-cobyla-c6a6ebed1a2c14a3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

