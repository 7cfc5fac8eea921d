# Campaign 'mixed-fleet': run `gnuplot plots.gp` in this folder.

set terminal pngcairo size 1000,638 noenhanced font "sans,10"
set output "energy.png"
reset
set multiplot title "Energy J1 + J2 against follower.journey_time [s]: mixed-fleet"
set xlabel "follower.journey_time [s]"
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
set multiplot title "Energy J1 + J2 against follower.journey_time [s]: mixed-fleet"
set xlabel "follower.journey_time [s]"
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
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: mixed-fleet"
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
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: mixed-fleet"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-bobyqa.dat" using 1:2 with steps linewidth 1 linecolor 1 title "bobyqa", "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 2 title "cobyla", "convergence-slsqp.dat" using 1:2 with steps linewidth 1 linecolor 3 title "slsqp"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-eef3c8ee7f45aa37-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 7600, bobyqa, J1 + J2 = 11017.849 J/kg"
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
plot "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-eef3c8ee7f45aa37-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 7600, bobyqa, J1 + J2 = 11017.849 J/kg"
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
plot "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-eef3c8ee7f45aa37-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 7600, bobyqa, J1 + J2 = 11017.849 J/kg"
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
set object 1 rectangle from 0,0 to 20,12.62283224733381 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.62283224733381 to 84,50.572892516119516 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.572892516119516 to 132,99.6503968219615 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.6503968219615 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,50.572892516119516 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.572892516119516 to 84,99.6503968219615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.6503968219615 to 132,136.03458816594807 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,136.03458816594807 to 144,146.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-eef3c8ee7f45aa37-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 7600, bobyqa, J1 + J2 = 11017.849 J/kg"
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
set object 1 rectangle from 0,0 to 20,12.62283224733381 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.62283224733381 to 84,50.572892516119516 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.572892516119516 to 132,99.6503968219615 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.6503968219615 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,50.572892516119516 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.572892516119516 to 84,99.6503968219615 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.6503968219615 to 132,136.03458816594807 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,136.03458816594807 to 144,146.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-slsqp-63295da2e727622a-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8000, slsqp, J1 + J2 = 10292.283 J/kg"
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
plot "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-slsqp-63295da2e727622a-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8000, slsqp, J1 + J2 = 10292.283 J/kg"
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
plot "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-slsqp-63295da2e727622a-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8000, slsqp, J1 + J2 = 10292.283 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.568424792512992 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.568424792512992 to 84,55.013106217827364 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,55.013106217827364 to 132,105.05760598202447 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.05760598202447 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,55.013106217827364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,55.013106217827364 to 84,105.05760598202447 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.05760598202447 to 132,142.13559324238636 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,142.13559324238636 to 144,153.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-slsqp-63295da2e727622a-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8000, slsqp, J1 + J2 = 10292.283 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.568424792512992 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.568424792512992 to 84,55.013106217827364 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,55.013106217827364 to 132,105.05760598202447 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.05760598202447 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,55.013106217827364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,55.013106217827364 to 84,105.05760598202447 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.05760598202447 to 132,142.13559324238636 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,142.13559324238636 to 144,153.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-slsqp-63295da2e727622a-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-cobyla-1b5d947e084c4723-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8400, cobyla, J1 + J2 = 9751.01 J/kg"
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
plot "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-1b5d947e084c4723-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8400, cobyla, J1 + J2 = 9751.01 J/kg"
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
plot "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-cobyla-1b5d947e084c4723-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8400, cobyla, J1 + J2 = 9751.01 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.943571430118997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.943571430118997 to 84,56.705329567024386 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.705329567024386 to 132,105.46054555152935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.46054555152935 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,56.705329567024386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.705329567024386 to 84,109.22600133047936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,109.22600133047936 to 132,148.30343502453027 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.30343502453027 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-1b5d947e084c4723-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8400, cobyla, J1 + J2 = 9751.01 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.943571430118997 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.943571430118997 to 84,56.705329567024386 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.705329567024386 to 132,105.46054555152935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.46054555152935 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,56.705329567024386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.705329567024386 to 84,109.22600133047936 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,109.22600133047936 to 132,148.30343502453027 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.30343502453027 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-1b5d947e084c4723-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-78336e956717064b-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8800, bobyqa, J1 + J2 = 9286.258 J/kg"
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
plot "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-78336e956717064b-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8800, bobyqa, J1 + J2 = 9286.258 J/kg"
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
plot "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-78336e956717064b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8800, bobyqa, J1 + J2 = 9286.258 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.284452055800086 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.284452055800086 to 84,58.22794170282565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,58.22794170282565 to 132,105.81625956435167 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.81625956435167 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,58.22794170282565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,58.22794170282565 to 84,113.35456079974216 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,113.35456079974216 to 132,154.46026491520257 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,154.46026491520257 to 144,166.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-78336e956717064b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8800, bobyqa, J1 + J2 = 9286.258 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.284452055800086 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.284452055800086 to 84,58.22794170282565 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,58.22794170282565 to 132,105.81625956435167 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.81625956435167 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,58.22794170282565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,58.22794170282565 to 84,113.35456079974216 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,113.35456079974216 to 132,154.46026491520257 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,154.46026491520257 to 144,166.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-cobyla-affdef93e0d1a057-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9200, cobyla, J1 + J2 = 8885.299 J/kg"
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
plot "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-affdef93e0d1a057-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9200, cobyla, J1 + J2 = 8885.299 J/kg"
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
plot "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-cobyla-affdef93e0d1a057-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9200, cobyla, J1 + J2 = 8885.299 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.592215638605968 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.592215638605968 to 84,59.592990715181074 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.592990715181074 to 132,106.13060380676312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.13060380676312 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,59.592990715181074 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.592990715181074 to 84,117.42154823209692 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,117.42154823209692 to 132,160.6020735466009 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,160.6020735466009 to 144,173.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-affdef93e0d1a057-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9200, cobyla, J1 + J2 = 8885.299 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.592215638605968 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.592215638605968 to 84,59.592990715181074 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.592990715181074 to 132,106.13060380676312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.13060380676312 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,59.592990715181074 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.592990715181074 to 84,117.42154823209692 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,117.42154823209692 to 132,160.6020735466009 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,160.6020735466009 to 144,173.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-affdef93e0d1a057-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-cobyla-38b742cd5e2df7a7-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9600, cobyla, J1 + J2 = 8538.049 J/kg"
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
plot "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-38b742cd5e2df7a7-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9600, cobyla, J1 + J2 = 8538.049 J/kg"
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
plot "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-cobyla-38b742cd5e2df7a7-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9600, cobyla, J1 + J2 = 8538.049 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.867074905222374 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.867074905222374 to 84,60.80598370608298 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,60.80598370608298 to 132,106.40669158882596 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.40669158882596 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,60.80598370608298 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,60.80598370608298 to 84,121.42209285671997 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,121.42209285671997 to 132,166.72816507425588 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,166.72816507425588 to 144,180 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-38b742cd5e2df7a7-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9600, cobyla, J1 + J2 = 8538.049 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.867074905222374 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.867074905222374 to 84,60.80598370608298 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,60.80598370608298 to 132,106.40669158882596 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.40669158882596 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,60.80598370608298 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,60.80598370608298 to 84,121.42209285671997 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,121.42209285671997 to 132,166.72816507425588 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,166.72816507425588 to 144,180 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-38b742cd5e2df7a7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-cobyla-cd339d875ae59c19-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10000, cobyla, J1 + J2 = 8236.249 J/kg"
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
plot "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-cd339d875ae59c19-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10000, cobyla, J1 + J2 = 8236.249 J/kg"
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
plot "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-cobyla-cd339d875ae59c19-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10000, cobyla, J1 + J2 = 8236.249 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.110063719676408 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.110063719676408 to 84,61.87453030148772 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.87453030148772 to 132,106.64760867994482 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64760867994482 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,61.87453030148772 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.87453030148772 to 84,125.35670589058573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,125.35670589058573 to 132,172.83890843190645 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,172.83890843190645 to 144,186.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-cd339d875ae59c19-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10000, cobyla, J1 + J2 = 8236.249 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.110063719676408 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.110063719676408 to 84,61.87453030148772 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.87453030148772 to 132,106.64760867994482 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64760867994482 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,61.87453030148772 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.87453030148772 to 84,125.35670589058573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,125.35670589058573 to 132,172.83890843190645 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,172.83890843190645 to 144,186.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-cobyla-824bc29c4f5a3f79-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10400, cobyla, J1 + J2 = 7973.047 J/kg"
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
plot "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-824bc29c4f5a3f79-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10400, cobyla, J1 + J2 = 7973.047 J/kg"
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
plot "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-cobyla-824bc29c4f5a3f79-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10400, cobyla, J1 + J2 = 7973.047 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.323063787272309 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.323063787272309 to 84,62.80890028297189 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,62.80890028297189 to 132,106.85665648957134 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.85665648957134 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,62.80890028297189 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,62.80890028297189 to 84,129.22878323408196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,129.22878323408196 to 132,178.93525003374128 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,178.93525003374128 to 144,193.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-824bc29c4f5a3f79-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10400, cobyla, J1 + J2 = 7973.047 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.323063787272309 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.323063787272309 to 84,62.80890028297189 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,62.80890028297189 to 132,106.85665648957134 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.85665648957134 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,62.80890028297189 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,62.80890028297189 to 84,129.22878323408196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,129.22878323408196 to 132,178.93525003374128 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,178.93525003374128 to 144,193.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-824bc29c4f5a3f79-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-cobyla-ddee9f35e93941d9-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10800, cobyla, J1 + J2 = 7742.708 J/kg"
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
plot "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-ddee9f35e93941d9-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10800, cobyla, J1 + J2 = 7742.708 J/kg"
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
plot "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-cobyla-ddee9f35e93941d9-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10800, cobyla, J1 + J2 = 7742.708 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.508598642296265 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.508598642296265 to 84,63.621434430364424 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,63.621434430364424 to 132,107.03730614280376 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.03730614280376 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,63.621434430364424 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,63.621434430364424 to 84,133.04344833955886 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,133.04344833955886 to 132,185.0184841142409 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,185.0184841142409 to 144,200 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-cobyla-ddee9f35e93941d9-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10800, cobyla, J1 + J2 = 7742.708 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.508598642296265 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.508598642296265 to 84,63.621434430364424 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,63.621434430364424 to 132,107.03730614280376 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.03730614280376 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,63.621434430364424 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,63.621434430364424 to 84,133.04344833955886 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,133.04344833955886 to 132,185.0184841142409 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,185.0184841142409 to 144,200 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-ddee9f35e93941d9-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

