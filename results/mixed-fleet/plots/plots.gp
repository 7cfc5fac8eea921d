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
set object 1 rectangle from 0,0 to 20,12.622831848763905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.622831848763905 to 84,50.57289061902872 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.57289061902872 to 132,99.65039599946105 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.65039599946105 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,50.57289061902872 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.57289061902872 to 84,99.65039599946105 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.65039599946105 to 132,136.03458734344775 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,136.03458734344775 to 144,146.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 1 rectangle from 0,0 to 20,12.622831848763905 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,12.622831848763905 to 84,50.57289061902872 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,50.57289061902872 to 132,99.65039599946105 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,99.65039599946105 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,50.57289061902872 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,50.57289061902872 to 84,99.65039599946105 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,99.65039599946105 to 132,136.03458734344775 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,136.03458734344775 to 144,146.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-eef3c8ee7f45aa37-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-8a3ef8ec7f566e6b-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8000, bobyqa, J1 + J2 = 10292.283 J/kg"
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
plot "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-8a3ef8ec7f566e6b-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8000, bobyqa, J1 + J2 = 10292.283 J/kg"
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
plot "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-8a3ef8ec7f566e6b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8000, bobyqa, J1 + J2 = 10292.283 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.568424796496073 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.568424796496073 to 84,55.013106236435334 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,55.013106236435334 to 132,105.05760602528085 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.05760602528085 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,55.013106236435334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,55.013106236435334 to 84,105.05760602528085 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.05760602528085 to 132,142.13559325099365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,142.13559325099365 to 144,153.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-8a3ef8ec7f566e6b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8000, bobyqa, J1 + J2 = 10292.283 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.568424796496073 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.568424796496073 to 84,55.013106236435334 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,55.013106236435334 to 132,105.05760602528085 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.05760602528085 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,55.013106236435334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,55.013106236435334 to 84,105.05760602528085 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,105.05760602528085 to 132,142.13559325099365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,142.13559325099365 to 144,153.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-8a3ef8ec7f566e6b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-7868edb7b0f29bb3-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8400, bobyqa, J1 + J2 = 9751.01 J/kg"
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
plot "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-7868edb7b0f29bb3-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 8400, bobyqa, J1 + J2 = 9751.01 J/kg"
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
plot "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-7868edb7b0f29bb3-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8400, bobyqa, J1 + J2 = 9751.01 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.943571759740435 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.943571759740435 to 84,56.705331045687885 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.705331045687885 to 132,105.46054589977952 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.46054589977952 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,56.705331045687885 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.705331045687885 to 84,109.22600207351425 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,109.22600207351425 to 132,148.30343517341257 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.30343517341257 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-7868edb7b0f29bb3-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 8400, bobyqa, J1 + J2 = 9751.01 J/kg"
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
set object 1 rectangle from 0,0 to 20,13.943571759740435 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,13.943571759740435 to 84,56.705331045687885 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,56.705331045687885 to 132,105.46054589977952 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.46054589977952 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,56.705331045687885 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,56.705331045687885 to 84,109.22600207351425 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,109.22600207351425 to 132,148.30343517341257 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,148.30343517341257 to 144,160 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-7868edb7b0f29bb3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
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
set object 1 rectangle from 0,0 to 20,14.284452071357096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.284452071357096 to 84,58.22794177207414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,58.22794177207414 to 132,105.81625958038663 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.81625958038663 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,58.22794177207414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,58.22794177207414 to 84,113.35456083411364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,113.35456083411364 to 132,154.46026492210618 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,154.46026492210618 to 144,166.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 1 rectangle from 0,0 to 20,14.284452071357096 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.284452071357096 to 84,58.22794177207414 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,58.22794177207414 to 132,105.81625958038663 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,105.81625958038663 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,58.22794177207414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,58.22794177207414 to 84,113.35456083411364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,113.35456083411364 to 132,154.46026492210618 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,154.46026492210618 to 144,166.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-78336e956717064b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-0a2ba6bdcb507b5f-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9200, bobyqa, J1 + J2 = 8885.299 J/kg"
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
plot "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-0a2ba6bdcb507b5f-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9200, bobyqa, J1 + J2 = 8885.299 J/kg"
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
plot "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-0a2ba6bdcb507b5f-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9200, bobyqa, J1 + J2 = 8885.299 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.592214062109045 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.592214062109045 to 84,59.59298374268742 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.59298374268742 to 132,106.1306022113151 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.1306022113151 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,59.59298374268742 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.59298374268742 to 84,117.42154479089105 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,117.42154479089105 to 132,160.60207285028017 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,160.60207285028017 to 144,173.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-0a2ba6bdcb507b5f-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9200, bobyqa, J1 + J2 = 8885.299 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.592214062109045 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.592214062109045 to 84,59.59298374268742 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,59.59298374268742 to 132,106.1306022113151 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.1306022113151 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,59.59298374268742 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,59.59298374268742 to 84,117.42154479089105 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,117.42154479089105 to 132,160.60207285028017 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,160.60207285028017 to 144,173.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-0a2ba6bdcb507b5f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-d231f7c47a3cff8f-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9600, bobyqa, J1 + J2 = 8538.049 J/kg"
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
plot "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-d231f7c47a3cff8f-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 9600, bobyqa, J1 + J2 = 8538.049 J/kg"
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
plot "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-d231f7c47a3cff8f-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9600, bobyqa, J1 + J2 = 8538.049 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.867075861993605 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.867075861993605 to 84,60.80598791994772 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,60.80598791994772 to 132,106.40669254298304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.40669254298304 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,60.80598791994772 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,60.80598791994772 to 84,121.42209492898515 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,121.42209492898515 to 132,166.72816549524137 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,166.72816549524137 to 144,180 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-d231f7c47a3cff8f-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 9600, bobyqa, J1 + J2 = 8538.049 J/kg"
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
set object 1 rectangle from 0,0 to 20,14.867075861993605 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,14.867075861993605 to 84,60.80598791994772 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,60.80598791994772 to 132,106.40669254298304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.40669254298304 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,60.80598791994772 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,60.80598791994772 to 84,121.42209492898515 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,121.42209492898515 to 132,166.72816549524137 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,166.72816549524137 to 144,180 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-d231f7c47a3cff8f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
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
set object 1 rectangle from 0,0 to 20,15.110060082822057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.110060082822057 to 84,61.87451433091535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.87451433091535 to 132,106.64760509429208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64760509429208 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,61.87451433091535 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.87451433091535 to 84,125.35669805516673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,125.35669805516673 to 132,172.83890683503313 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,172.83890683503313 to 144,186.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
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
set object 1 rectangle from 0,0 to 20,15.110060082822057 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.110060082822057 to 84,61.87451433091535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,61.87451433091535 to 132,106.64760509429208 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.64760509429208 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,61.87451433091535 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,61.87451433091535 to 84,125.35669805516673 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,125.35669805516673 to 132,172.83890683503313 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,172.83890683503313 to 144,186.66666666666666 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-cobyla-cd339d875ae59c19-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-24a303d61f40a491-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10400, bobyqa, J1 + J2 = 7973.047 J/kg"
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
plot "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-24a303d61f40a491-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10400, bobyqa, J1 + J2 = 7973.047 J/kg"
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
plot "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-bobyqa-24a303d61f40a491-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10400, bobyqa, J1 + J2 = 7973.047 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.323065164207568 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.323065164207568 to 84,62.80890631739711 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,62.80890631739711 to 132,106.85665783502942 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.85665783502942 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,62.80890631739711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,62.80890631739711 to 84,129.22878618984285 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,129.22878618984285 to 132,178.9352506377517 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,178.9352506377517 to 144,193.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-bobyqa-24a303d61f40a491-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10400, bobyqa, J1 + J2 = 7973.047 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.323065164207568 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.323065164207568 to 84,62.80890631739711 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,62.80890631739711 to 132,106.85665783502942 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,106.85665783502942 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,62.80890631739711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,62.80890631739711 to 84,129.22878618984285 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,129.22878618984285 to 132,178.9352506377517 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,178.9352506377517 to 144,193.33333333333334 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-bobyqa-24a303d61f40a491-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "passenger-freight-slsqp-7ed7aea049f452d8-speed.png"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10800, slsqp, J1 + J2 = 7742.708 J/kg"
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
plot "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "passenger-freight-slsqp-7ed7aea049f452d8-speed.svg"
reset
set title "Speed profiles v(x): passenger-freight, follower.journey_time = 10800, slsqp, J1 + J2 = 7742.708 J/kg"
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
plot "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "passenger-freight-slsqp-7ed7aea049f452d8-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10800, slsqp, J1 + J2 = 7742.708 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.508600494278154 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.508600494278154 to 84,63.62144253581364 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,63.62144253581364 to 132,107.03730793980573 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.03730793980573 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,63.62144253581364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,63.62144253581364 to 84,133.04345230495872 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,133.04345230495872 to 132,185.01848492625444 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,185.01848492625444 to 144,200 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "passenger-freight-slsqp-7ed7aea049f452d8-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): passenger-freight, follower.journey_time = 10800, slsqp, J1 + J2 = 7742.708 J/kg"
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
set object 1 rectangle from 0,0 to 20,15.508600494278154 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 20,15.508600494278154 to 84,63.62144253581364 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 84,63.62144253581364 to 132,107.03730793980573 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 132,107.03730793980573 to 144,120 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 0,20 to 20,63.62144253581364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 6 rectangle from 20,63.62144253581364 to 84,133.04345230495872 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 7 rectangle from 84,133.04345230495872 to 132,185.01848492625444 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 8 rectangle from 132,185.01848492625444 to 144,200 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "passenger-freight-slsqp-7ed7aea049f452d8-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

