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
set object 2 rectangle from 20,10.8 to 84,49.40104341067484 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,49.40104341067484 to 132,92.76650630177032 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,92.76650630177032 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,10.8 to 20,49.40104341067484 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,49.40104341067484 to 84,92.76650630177032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,92.76650630177032 to 132,121.77462595460719 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,121.77462595460719 to 144,130.8 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 2 rectangle from 20,10.8 to 84,49.40104341067484 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,49.40104341067484 to 132,92.76650630177032 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,92.76650630177032 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,10.8 to 20,49.40104341067484 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,49.40104341067484 to 84,92.76650630177032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,92.76650630177032 to 132,121.77462595460719 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,121.77462595460719 to 144,130.8 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-090c75342dcfe093-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-0b50ffb87b9139d9-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 700, bobyqa, J1 + J2 = 10506.413 J/kg"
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
plot "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-0b50ffb87b9139d9-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 700, bobyqa, J1 + J2 = 10506.413 J/kg"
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
plot "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-0b50ffb87b9139d9-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 700, bobyqa, J1 + J2 = 10506.413 J/kg"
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
set object 2 rectangle from 20,11.666666666666666 to 84,50.47282236404685 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.47282236404685 to 132,93.70462479037288 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,93.70462479037288 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,11.666666666666666 to 20,50.47282236404685 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.47282236404685 to 84,93.70462479037288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,93.70462479037288 to 132,122.65627110172663 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,122.65627110172663 to 144,131.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-0b50ffb87b9139d9-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 700, bobyqa, J1 + J2 = 10506.413 J/kg"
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
set object 2 rectangle from 20,11.666666666666666 to 84,50.47282236404685 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.47282236404685 to 132,93.70462479037288 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,93.70462479037288 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,11.666666666666666 to 20,50.47282236404685 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.47282236404685 to 84,93.70462479037288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,93.70462479037288 to 132,122.65627110172663 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,122.65627110172663 to 144,131.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-0b50ffb87b9139d9-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-slsqp-bb06a4cbdb5feb42-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 800, slsqp, J1 + J2 = 10268.077 J/kg"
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
plot "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-bb06a4cbdb5feb42-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 800, slsqp, J1 + J2 = 10268.077 J/kg"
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
plot "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-slsqp-bb06a4cbdb5feb42-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 800, slsqp, J1 + J2 = 10268.077 J/kg"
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
set object 1 rectangle from 0,0 to 20,12.91243310058049 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.91243310058049 to 84,51.862708934886086 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,51.862708934886086 to 132,95.19214936890924 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,95.19214936890924 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,13.333333333333334 to 20,51.862708934886086 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,51.862708934886086 to 84,95.19214936890924 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,95.19214936890924 to 132,124.28521624564652 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,124.28521624564652 to 144,133.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-bb06a4cbdb5feb42-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 800, slsqp, J1 + J2 = 10268.077 J/kg"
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
set object 1 rectangle from 0,0 to 20,12.91243310058049 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.91243310058049 to 84,51.862708934886086 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,51.862708934886086 to 132,95.19214936890924 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,95.19214936890924 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,13.333333333333334 to 20,51.862708934886086 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,51.862708934886086 to 84,95.19214936890924 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,95.19214936890924 to 132,124.28521624564652 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,124.28521624564652 to 144,133.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-bb06a4cbdb5feb42-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-0a5e6327afc6be2d-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 900, bobyqa, J1 + J2 = 10070.939 J/kg"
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
plot "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-0a5e6327afc6be2d-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 900, bobyqa, J1 + J2 = 10070.939 J/kg"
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
plot "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-0a5e6327afc6be2d-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 900, bobyqa, J1 + J2 = 10070.939 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.048063073638096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.048063073638096 to 84,52.50818542096757 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,52.50818542096757 to 132,96.32653344229035 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,96.32653344229035 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,15 to 20,52.50818542096757 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,52.50818542096757 to 84,96.32653344229035 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,96.32653344229035 to 132,125.839827561117 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,125.839827561117 to 144,135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-0a5e6327afc6be2d-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 900, bobyqa, J1 + J2 = 10070.939 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.048063073638096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.048063073638096 to 84,52.50818542096757 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,52.50818542096757 to 132,96.32653344229035 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,96.32653344229035 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,15 to 20,52.50818542096757 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,52.50818542096757 to 84,96.32653344229035 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,96.32653344229035 to 132,125.839827561117 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,125.839827561117 to 144,135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-0a5e6327afc6be2d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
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
set object 1 rectangle from 0,0 to 20,13.183859573948613 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.183859573948613 to 84,53.15011030427563 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,53.15011030427563 to 132,97.44394729627871 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,97.44394729627871 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,16.666666666666668 to 20,53.15011030427563 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,53.15011030427563 to 84,97.44394729627871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,97.44394729627871 to 132,127.39068080992615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,127.39068080992615 to 144,136.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 1 rectangle from 0,0 to 20,13.183859573948613 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.183859573948613 to 84,53.15011030427563 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,53.15011030427563 to 132,97.44394729627871 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,97.44394729627871 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,16.666666666666668 to 20,53.15011030427563 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,53.15011030427563 to 84,97.44394729627871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,97.44394729627871 to 132,127.39068080992615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,127.39068080992615 to 144,136.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-7db8ec336155e83b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-slsqp-8c730a530735e512-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1200, slsqp, J1 + J2 = 9534.493 J/kg"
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
plot "seed-example-slsqp-8c730a530735e512-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-8c730a530735e512-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-8c730a530735e512-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1200, slsqp, J1 + J2 = 9534.493 J/kg"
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
plot "seed-example-slsqp-8c730a530735e512-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-8c730a530735e512-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-slsqp-8c730a530735e512-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1200, slsqp, J1 + J2 = 9534.493 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.45397188821599 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.45397188821599 to 84,54.41538146827868 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,54.41538146827868 to 132,99.60835670875996 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.60835670875996 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,54.41538146827868 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,54.41538146827868 to 84,99.60835670875996 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.60835670875996 to 132,130.47695255885148 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,130.47695255885148 to 144,140 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-8c730a530735e512-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-8c730a530735e512-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-8c730a530735e512-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1200, slsqp, J1 + J2 = 9534.493 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.45397188821599 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.45397188821599 to 84,54.41538146827868 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,54.41538146827868 to 132,99.60835670875996 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.60835670875996 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,54.41538146827868 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,54.41538146827868 to 84,99.60835670875996 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.60835670875996 to 132,130.47695255885148 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,130.47695255885148 to 144,140 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-8c730a530735e512-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-8c730a530735e512-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-slsqp-45c8ed8ed3a6c1a2-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1500, slsqp, J1 + J2 = 9079.911 J/kg"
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
plot "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-45c8ed8ed3a6c1a2-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1500, slsqp, J1 + J2 = 9079.911 J/kg"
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
plot "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-slsqp-45c8ed8ed3a6c1a2-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1500, slsqp, J1 + J2 = 9079.911 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.846117384475718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.846117384475718 to 84,56.22813951464142 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.22813951464142 to 132,102.57898758392157 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,102.57898758392157 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,25 to 20,56.22813951464142 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.22813951464142 to 84,102.57898758392157 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,102.57898758392157 to 132,135.04636605193144 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,135.04636605193144 to 144,145 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-45c8ed8ed3a6c1a2-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1500, slsqp, J1 + J2 = 9079.911 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.846117384475718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.846117384475718 to 84,56.22813951464142 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.22813951464142 to 132,102.57898758392157 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,102.57898758392157 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,25 to 20,56.22813951464142 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.22813951464142 to 84,102.57898758392157 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,102.57898758392157 to 132,135.04636605193144 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,135.04636605193144 to 144,145 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-45c8ed8ed3a6c1a2-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-2221cde127b2496b-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1800, bobyqa, J1 + J2 = 8710.952 J/kg"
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
plot "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-2221cde127b2496b-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 1800, bobyqa, J1 + J2 = 8710.952 J/kg"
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
plot "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-2221cde127b2496b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1800, bobyqa, J1 + J2 = 8710.952 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.209531520305012 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.209531520305012 to 84,57.88473718524825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,57.88473718524825 to 132,105.03599982758102 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.03599982758102 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,30 to 20,57.88473718524825 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,57.88473718524825 to 84,105.03599982758102 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.03599982758102 to 132,139.50445682095992 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,139.50445682095992 to 144,150 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-2221cde127b2496b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 1800, bobyqa, J1 + J2 = 8710.952 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.209531520305012 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.209531520305012 to 84,57.88473718524825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,57.88473718524825 to 132,105.03599982758102 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.03599982758102 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,30 to 20,57.88473718524825 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,57.88473718524825 to 84,105.03599982758102 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.03599982758102 to 132,139.50445682095992 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,139.50445682095992 to 144,150 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-2221cde127b2496b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-slsqp-cf3f832e1975ebba-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2100, slsqp, J1 + J2 = 8428.118 J/kg"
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
plot "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-cf3f832e1975ebba-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2100, slsqp, J1 + J2 = 8428.118 J/kg"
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
plot "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-slsqp-cf3f832e1975ebba-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2100, slsqp, J1 + J2 = 8428.118 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.60846584076337 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.60846584076337 to 84,59.66485177467769 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.66485177467769 to 132,106.14704175768247 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.14704175768247 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,35 to 20,59.66485177467769 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.66485177467769 to 84,107.90375167726013 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,107.90375167726013 to 132,144.0485681807022 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,144.0485681807022 to 144,155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-slsqp-cf3f832e1975ebba-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2100, slsqp, J1 + J2 = 8428.118 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.60846584076337 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.60846584076337 to 84,59.66485177467769 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.66485177467769 to 132,106.14704175768247 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.14704175768247 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,35 to 20,59.66485177467769 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.66485177467769 to 84,107.90375167726013 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,107.90375167726013 to 132,144.0485681807022 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,144.0485681807022 to 144,155 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-slsqp-cf3f832e1975ebba-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-5b1c67b9277d3873-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2400, bobyqa, J1 + J2 = 8208.198 J/kg"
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
plot "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-5b1c67b9277d3873-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2400, bobyqa, J1 + J2 = 8208.198 J/kg"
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
plot "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-5b1c67b9277d3873-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2400, bobyqa, J1 + J2 = 8208.198 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.105968330952463 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.105968330952463 to 84,61.85654576962682 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.85654576962682 to 132,106.64357058109513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64357058109513 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,40 to 20,61.85654576962682 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.85654576962682 to 84,111.52223808833205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,111.52223808833205 to 132,148.75249828571853 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.75249828571853 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-5b1c67b9277d3873-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2400, bobyqa, J1 + J2 = 8208.198 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.105968330952463 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.105968330952463 to 84,61.85654576962682 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.85654576962682 to 132,106.64357058109513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64357058109513 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,40 to 20,61.85654576962682 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.85654576962682 to 84,111.52223808833205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,111.52223808833205 to 132,148.75249828571853 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.75249828571853 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-5b1c67b9277d3873-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "seed-example-bobyqa-7dd53926fbf75a3f-speed.png"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2700, bobyqa, J1 + J2 = 8053.763 J/kg"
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
plot "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-7dd53926fbf75a3f-speed.svg"
reset
set title "Speed profiles v(x): seed-example, follower.depart = 2700, bobyqa, J1 + J2 = 8053.763 J/kg"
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
plot "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "seed-example-bobyqa-7dd53926fbf75a3f-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2700, bobyqa, J1 + J2 = 8053.763 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.6996631012462 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.6996631012462 to 84,64.45720984650573 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,64.45720984650573 to 132,107.22208863880465 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.22208863880465 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,45 to 20,64.45720984650573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,64.45720984650573 to 84,115.34250290042455 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,115.34250290042455 to 132,153.49927914786477 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,153.49927914786477 to 144,165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "seed-example-bobyqa-7dd53926fbf75a3f-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): seed-example, follower.depart = 2700, bobyqa, J1 + J2 = 8053.763 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.6996631012462 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.6996631012462 to 84,64.45720984650573 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,64.45720984650573 to 132,107.22208863880465 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.22208863880465 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,45 to 20,64.45720984650573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,64.45720984650573 to 84,115.34250290042455 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,115.34250290042455 to 132,153.49927914786477 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,153.49927914786477 to 144,165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "seed-example-bobyqa-7dd53926fbf75a3f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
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
set object 1 rectangle from 0,0 to 20,16.395937028533826 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.395937028533826 to 84,67.49974482440297 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,67.49974482440297 to 132,107.88689668445025 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.88689668445025 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,50 to 20,67.49974482440297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,67.49974482440297 to 84,119.38195853683888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,119.38195853683888 to 132,158.29286999324125 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,158.29286999324125 to 144,170 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 1 rectangle from 0,0 to 20,16.395937028533826 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,16.395937028533826 to 84,67.49974482440297 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,67.49974482440297 to 132,107.88689668445025 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.88689668445025 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,50 to 20,67.49974482440297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,67.49974482440297 to 84,119.38195853683888 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,119.38195853683888 to 132,158.29286999324125 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,158.29286999324125 to 144,170 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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

