# Campaign 'fleet-headway': run `gnuplot plots.gp` in this folder.

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "energy.png"
reset
set multiplot title "Energy J1 + J2 against fleet.headway [s]: fleet-headway"
set xlabel "fleet.headway [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 2 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", "energy.dat" index 1 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "slsqp"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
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
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", NaN with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "slsqp"
unset multiplot
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "energy.svg"
reset
set multiplot title "Energy J1 + J2 against fleet.headway [s]: fleet-headway"
set xlabel "fleet.headway [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 2 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", "energy.dat" index 1 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "slsqp"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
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
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla", NaN with linespoints linewidth 1.5 linecolor rgb "#d62728" dashtype 2 pointtype 4 pointsize 1.5 title "slsqp"
unset multiplot
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "convergence.png"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: fleet-headway"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla", "convergence-slsqp.dat" using 1:2 with steps linewidth 1 linecolor 2 title "slsqp"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "convergence.svg"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: fleet-headway"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla", "convergence-slsqp.dat" using 1:2 with steps linewidth 1 linecolor 2 title "slsqp"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-26d670a92051f0e3-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 207, cobyla, J = 2146.373 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-26d670a92051f0e3-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 207, cobyla, J = 2146.373 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-26d670a92051f0e3-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 207, cobyla, J = 2146.373 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447626 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447626 to 10.1,10.056481543492932 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492932 to 12.6,12.534133145475312 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475312 to 15,15.225107468049407 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049407 to 17.8,18.88870692136472 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136472 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995884 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995884 to 5.2,9.387928000267603 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267603 to 7.4,11.598768303303821 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303821 to 10.1,14.312072311575541 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575541 to 12.6,16.824390837753057 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837753057 to 15,19.24200272548914 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.24200272548914 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824696 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824696 to 5.2,12.907694132547778 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547778 to 7.4,15.000811849285105 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849285105 to 10.1,17.569638138008187 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.569638138008187 to 12.6,19.963973952092452 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.963973952092452 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083782 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083782 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.618874515459982 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.618874515459982 to 5.2,16.285346181288443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181288443 to 7.4,18.458026797889413 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889413 to 10.1,21.124498463717874 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717874 to 12.6,23.59345370985534 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.59345370985534 to 15,26.029233114913715 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114913715 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992556 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992556 to 5.2,19.699911721582694 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.699911721582694 to 7.4,21.806906731841323 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.806906731841323 to 10.1,24.392764244431465 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.392764244431465 to 12.6,26.818417304249248 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.818417304249248 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.88612269400499 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.88612269400499 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.47462399199653 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.47462399199653 to 5.2,23.187928000270094 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.187928000270094 to 7.4,25.398768303307804 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303307804 to 10.1,28.11207231158136 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.11207231158136 to 12.6,30.624390837760583 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.624390837760583 to 15,33.04200272549806 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272549806 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.3 to 20,39.75 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-26d670a92051f0e3-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 207, cobyla, J = 2146.373 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447626 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447626 to 10.1,10.056481543492932 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492932 to 12.6,12.534133145475312 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475312 to 15,15.225107468049407 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049407 to 17.8,18.88870692136472 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136472 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995884 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995884 to 5.2,9.387928000267603 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267603 to 7.4,11.598768303303821 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303821 to 10.1,14.312072311575541 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575541 to 12.6,16.824390837753057 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837753057 to 15,19.24200272548914 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.24200272548914 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824696 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824696 to 5.2,12.907694132547778 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547778 to 7.4,15.000811849285105 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849285105 to 10.1,17.569638138008187 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.569638138008187 to 12.6,19.963973952092452 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.963973952092452 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083782 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083782 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.618874515459982 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.618874515459982 to 5.2,16.285346181288443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181288443 to 7.4,18.458026797889413 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889413 to 10.1,21.124498463717874 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717874 to 12.6,23.59345370985534 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.59345370985534 to 15,26.029233114913715 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114913715 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992556 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992556 to 5.2,19.699911721582694 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.699911721582694 to 7.4,21.806906731841323 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.806906731841323 to 10.1,24.392764244431465 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.392764244431465 to 12.6,26.818417304249248 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.818417304249248 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.88612269400499 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.88612269400499 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.47462399199653 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.47462399199653 to 5.2,23.187928000270094 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.187928000270094 to 7.4,25.398768303307804 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303307804 to 10.1,28.11207231158136 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.11207231158136 to 12.6,30.624390837760583 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.624390837760583 to 15,33.04200272549806 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272549806 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.3 to 20,39.75 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-afbdff8eb6bca84b-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 210, cobyla, J = 2141.711 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-afbdff8eb6bca84b-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 210, cobyla, J = 2141.711 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-afbdff8eb6bca84b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 210, cobyla, J = 2141.711 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.69213165586549 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.69213165586549 to 7.4,7.637230838447638 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447638 to 10.1,10.056481543492948 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492948 to 12.6,12.534133145475334 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475334 to 15,15.225107468049433 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049433 to 17.8,18.888706921364754 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364754 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5 to 2.5,6.7180812629563755 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.7180812629563755 to 5.2,9.412450700873451 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.412450700873451 to 7.4,11.60786283547255 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.60786283547255 to 10.1,14.302232273389624 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.302232273389624 to 12.6,16.79701878997951 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.79701878997951 to 15,19.206080539506267 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.206080539506267 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.966498476754287 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.966498476754287 to 7.4,15.025772678045747 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.025772678045747 to 10.1,17.55306374326709 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.55306374326709 to 12.6,19.93599952825618 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.93599952825618 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.006554121405166 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.006554121405166 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.76255137235424 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.76255137235424 to 5.2,16.404856149602704 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.404856149602704 to 7.4,18.557845227360712 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227360712 to 10.1,21.200150004609174 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004609174 to 12.6,23.646728502061457 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.646728502061457 to 15,26.090362761607125 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.090362761607125 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.308169018198175 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.308169018198175 to 5.2,19.85060858696344 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696344 to 7.4,21.922226013364764 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.922226013364764 to 10.1,24.464665582130024 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.464665582130024 to 12.6,26.888733965616723 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.888733965616723 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831972 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831972 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262957078 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262957078 to 5.2,23.412450700876228 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.412450700876228 to 7.4,25.60786283547702 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547702 to 10.1,28.302232273396175 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273396175 to 12.6,30.797018789987987 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.797018789987987 to 15,33.20608053951616 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053951616 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.5 to 20,40 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-afbdff8eb6bca84b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 210, cobyla, J = 2141.711 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.69213165586549 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.69213165586549 to 7.4,7.637230838447638 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447638 to 10.1,10.056481543492948 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492948 to 12.6,12.534133145475334 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475334 to 15,15.225107468049433 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049433 to 17.8,18.888706921364754 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364754 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5 to 2.5,6.7180812629563755 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.7180812629563755 to 5.2,9.412450700873451 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.412450700873451 to 7.4,11.60786283547255 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.60786283547255 to 10.1,14.302232273389624 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.302232273389624 to 12.6,16.79701878997951 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.79701878997951 to 15,19.206080539506267 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.206080539506267 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.966498476754287 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.966498476754287 to 7.4,15.025772678045747 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.025772678045747 to 10.1,17.55306374326709 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.55306374326709 to 12.6,19.93599952825618 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.93599952825618 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.006554121405166 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.006554121405166 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.76255137235424 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.76255137235424 to 5.2,16.404856149602704 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.404856149602704 to 7.4,18.557845227360712 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227360712 to 10.1,21.200150004609174 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004609174 to 12.6,23.646728502061457 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.646728502061457 to 15,26.090362761607125 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.090362761607125 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.308169018198175 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.308169018198175 to 5.2,19.85060858696344 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696344 to 7.4,21.922226013364764 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.922226013364764 to 10.1,24.464665582130024 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.464665582130024 to 12.6,26.888733965616723 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.888733965616723 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831972 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831972 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262957078 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262957078 to 5.2,23.412450700876228 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.412450700876228 to 7.4,25.60786283547702 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547702 to 10.1,28.302232273396175 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273396175 to 12.6,30.797018789987987 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.797018789987987 to 15,33.20608053951616 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053951616 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.5 to 20,40 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-d5720c094b557271-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 215, cobyla, J = 2135.998 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-d5720c094b557271-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-d5720c094b557271-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-d5720c094b557271-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 215, cobyla, J = 2135.998 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-d5720c094b557271-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-d5720c094b557271-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-d5720c094b557271-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-d5720c094b557271-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 215, cobyla, J = 2135.998 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655867994 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655867994 to 7.4,7.637230838452365 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838452365 to 10.1,10.05648154350011 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154350011 to 12.6,12.534133145484839 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145484839 to 15,15.225107468061845 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468061845 to 17.8,18.888706921381935 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921381935 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649283293233 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649283293233 to 5.2,9.452014983692154 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.452014983692154 to 7.4,11.620535184017202 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620535184017202 to 10.1,14.281900884416123 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900884416123 to 12.6,16.746128384785496 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128384785496 to 15,19.147508298571562 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298571562 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839172 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839172 to 7.4,15.052751498352187 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.052751498352187 to 10.1,17.499020767481795 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.499020767481795 to 12.6,19.89044798517696 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.89044798517696 to 15,22.50016959946824 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.50016959946824 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664416991 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664416991 to 5.2,16.6020388190364 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.6020388190364 to 7.4,18.72010442650407 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.72010442650407 to 10.1,21.319548581123474 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581123474 to 12.6,23.726441316882187 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316882187 to 15,26.19346150084749 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.19346150084749 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340465 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340465 to 5.2,20.09262518521913 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.09262518521913 to 7.4,22.0943221701573 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.0943221701573 to 10.1,24.55415953898655 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.55415953898655 to 12.6,27.00675420280476 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.00675420280476 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.12398261662658 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.12398261662658 to 5.2,23.785348317025555 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.785348317025555 to 7.4,25.953868517350642 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.953868517350642 to 10.1,28.61523421774961 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.61523421774961 to 12.6,31.079461718119028 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718119028 to 15,33.48084163190512 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190512 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.833333333333336 to 20,40.416666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-d5720c094b557271-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-d5720c094b557271-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 215, cobyla, J = 2135.998 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655867994 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655867994 to 7.4,7.637230838452365 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838452365 to 10.1,10.05648154350011 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154350011 to 12.6,12.534133145484839 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145484839 to 15,15.225107468061845 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468061845 to 17.8,18.888706921381935 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921381935 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649283293233 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649283293233 to 5.2,9.452014983692154 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.452014983692154 to 7.4,11.620535184017202 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620535184017202 to 10.1,14.281900884416123 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900884416123 to 12.6,16.746128384785496 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128384785496 to 15,19.147508298571562 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298571562 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839172 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839172 to 7.4,15.052751498352187 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.052751498352187 to 10.1,17.499020767481795 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.499020767481795 to 12.6,19.89044798517696 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.89044798517696 to 15,22.50016959946824 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.50016959946824 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664416991 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664416991 to 5.2,16.6020388190364 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.6020388190364 to 7.4,18.72010442650407 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.72010442650407 to 10.1,21.319548581123474 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581123474 to 12.6,23.726441316882187 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316882187 to 15,26.19346150084749 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.19346150084749 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340465 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340465 to 5.2,20.09262518521913 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.09262518521913 to 7.4,22.0943221701573 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.0943221701573 to 10.1,24.55415953898655 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.55415953898655 to 12.6,27.00675420280476 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.00675420280476 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.12398261662658 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.12398261662658 to 5.2,23.785348317025555 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.785348317025555 to 7.4,25.953868517350642 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.953868517350642 to 10.1,28.61523421774961 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.61523421774961 to 12.6,31.079461718119028 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718119028 to 15,33.48084163190512 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190512 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.833333333333336 to 20,40.416666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-d5720c094b557271-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-d5720c094b557271-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-451217f91d3b8550-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 220, cobyla, J = 2132.966 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-451217f91d3b8550-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-451217f91d3b8550-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 220, cobyla, J = 2132.966 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-451217f91d3b8550-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-451217f91d3b8550-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 220, cobyla, J = 2132.966 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655868546 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655868546 to 7.4,7.637230838453406 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838453406 to 10.1,10.056481543501695 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543501695 to 12.6,12.534133145486935 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145486935 to 15,15.225107468064584 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468064584 to 17.8,18.888706921385726 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921385726 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340617 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340617 to 5.2,9.490088436042637 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042637 to 7.4,11.63023128150354 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.63023128150354 to 10.1,14.25677022820556 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.25677022820556 to 12.6,16.688750734411133 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734411133 to 15,19.090524150814993 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150814993 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355434 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355434 to 7.4,15.103062290692192 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.103062290692192 to 10.1,17.488014824158718 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.488014824158718 to 12.6,19.90462959823298 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.90462959823298 to 15,22.546662351197117 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.546662351197117 to 17.8,26.184547229523126 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.184547229523126 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.243760238518226 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.243760238518226 to 5.2,16.796819566505732 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566505732 to 7.4,18.87709013005111 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.87709013005111 to 10.1,21.430149458038613 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.430149458038613 to 12.6,23.797336199226397 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.797336199226397 to 15,26.298053061751258 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.298053061751258 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.35879832253215 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.35879832253215 to 7.4,22.30389750511429 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.30389750511429 to 10.1,24.723148210159593 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.723148210159593 to 12.6,27.200799812141973 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812141973 to 15,29.89177413471607 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.89177413471607 to 17.8,33.55537358803138 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358803138 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.333333333333332 to 2.5,21.53021615600728 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.53021615600728 to 5.2,24.156755102709287 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.156755102709287 to 7.4,26.296897948170184 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.296897948170184 to 10.1,28.92343689487219 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.92343689487219 to 12.6,31.355417401077755 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.355417401077755 to 15,33.757190817481614 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.757190817481614 to 17.8,37.166666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.166666666666664 to 20,40.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-451217f91d3b8550-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-451217f91d3b8550-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 220, cobyla, J = 2132.966 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655868546 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655868546 to 7.4,7.637230838453406 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838453406 to 10.1,10.056481543501695 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543501695 to 12.6,12.534133145486935 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145486935 to 15,15.225107468064584 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468064584 to 17.8,18.888706921385726 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921385726 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340617 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340617 to 5.2,9.490088436042637 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042637 to 7.4,11.63023128150354 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.63023128150354 to 10.1,14.25677022820556 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.25677022820556 to 12.6,16.688750734411133 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734411133 to 15,19.090524150814993 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150814993 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355434 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355434 to 7.4,15.103062290692192 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.103062290692192 to 10.1,17.488014824158718 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.488014824158718 to 12.6,19.90462959823298 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.90462959823298 to 15,22.546662351197117 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.546662351197117 to 17.8,26.184547229523126 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.184547229523126 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.243760238518226 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.243760238518226 to 5.2,16.796819566505732 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566505732 to 7.4,18.87709013005111 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.87709013005111 to 10.1,21.430149458038613 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.430149458038613 to 12.6,23.797336199226397 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.797336199226397 to 15,26.298053061751258 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.298053061751258 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.35879832253215 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.35879832253215 to 7.4,22.30389750511429 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.30389750511429 to 10.1,24.723148210159593 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.723148210159593 to 12.6,27.200799812141973 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812141973 to 15,29.89177413471607 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.89177413471607 to 17.8,33.55537358803138 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358803138 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.333333333333332 to 2.5,21.53021615600728 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.53021615600728 to 5.2,24.156755102709287 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.156755102709287 to 7.4,26.296897948170184 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.296897948170184 to 10.1,28.92343689487219 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.92343689487219 to 12.6,31.355417401077755 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.355417401077755 to 15,33.757190817481614 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.757190817481614 to 17.8,37.166666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.166666666666664 to 20,40.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-451217f91d3b8550-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-451217f91d3b8550-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-8a852cc3bc92ed69-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 225, cobyla, J = 2131.488 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-8a852cc3bc92ed69-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 225, cobyla, J = 2131.488 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-8a852cc3bc92ed69-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 225, cobyla, J = 2131.488 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.6921316558670565 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.6921316558670565 to 7.4,7.637230838450597 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838450597 to 10.1,10.056481543497428 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543497428 to 12.6,12.534133145481285 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145481285 to 15,15.2251074680572 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680572 to 17.8,18.888706921375512 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921375512 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887790696 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887790696 to 5.2,9.526823128493582 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493582 to 7.4,11.637061694992232 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694992232 to 10.1,14.226899935695117 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935695117 to 12.6,16.624898306716307 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306716307 to 15,19.03508986372942 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03508986372942 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365021942 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365021942 to 7.4,15.269728957358518 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358518 to 10.1,17.65468149082484 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.65468149082484 to 12.6,20.071296264898933 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.071296264898933 to 15,22.713329017862854 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017862854 to 17.8,26.35121389618849 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.35121389618849 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878527 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878527 to 5.2,16.9892903978065 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.9892903978065 to 7.4,19.028476939081145 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.028476939081145 to 10.1,21.531114967009117 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.531114967009117 to 12.6,23.86997030700651 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.86997030700651 to 15,26.404107291535876 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291535876 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.69213165586548 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.69213165586548 to 7.4,22.63723083844763 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844763 to 10.1,25.056481543492925 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.056481543492925 to 12.6,27.534133145475312 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.534133145475312 to 15,30.225107468049412 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.225107468049412 to 17.8,33.888706921364715 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.888706921364715 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.75 to 2.5,21.936984887790665 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.936984887790665 to 5.2,24.526823128493422 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.526823128493422 to 7.4,26.637061694991964 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.637061694991964 to 10.1,29.226899935694714 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.226899935694714 to 12.6,31.62489830671579 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.62489830671579 to 15,34.03508986372886 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.03508986372886 to 17.8,37.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.5 to 20,41.25 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-8a852cc3bc92ed69-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 225, cobyla, J = 2131.488 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.6921316558670565 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.6921316558670565 to 7.4,7.637230838450597 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838450597 to 10.1,10.056481543497428 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543497428 to 12.6,12.534133145481285 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145481285 to 15,15.2251074680572 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680572 to 17.8,18.888706921375512 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921375512 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887790696 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887790696 to 5.2,9.526823128493582 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493582 to 7.4,11.637061694992232 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694992232 to 10.1,14.226899935695117 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935695117 to 12.6,16.624898306716307 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306716307 to 15,19.03508986372942 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03508986372942 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365021942 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365021942 to 7.4,15.269728957358518 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358518 to 10.1,17.65468149082484 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.65468149082484 to 12.6,20.071296264898933 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.071296264898933 to 15,22.713329017862854 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017862854 to 17.8,26.35121389618849 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.35121389618849 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878527 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878527 to 5.2,16.9892903978065 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.9892903978065 to 7.4,19.028476939081145 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.028476939081145 to 10.1,21.531114967009117 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.531114967009117 to 12.6,23.86997030700651 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.86997030700651 to 15,26.404107291535876 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291535876 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.69213165586548 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.69213165586548 to 7.4,22.63723083844763 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844763 to 10.1,25.056481543492925 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.056481543492925 to 12.6,27.534133145475312 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.534133145475312 to 15,30.225107468049412 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.225107468049412 to 17.8,33.888706921364715 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.888706921364715 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.75 to 2.5,21.936984887790665 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.936984887790665 to 5.2,24.526823128493422 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.526823128493422 to 7.4,26.637061694991964 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.637061694991964 to 10.1,29.226899935694714 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.226899935694714 to 12.6,31.62489830671579 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.62489830671579 to 15,34.03508986372886 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.03508986372886 to 17.8,37.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.5 to 20,41.25 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-8a852cc3bc92ed69-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-330aad13ae43b7db-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 230, cobyla, J = 2130.985 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-330aad13ae43b7db-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 230, cobyla, J = 2130.985 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-330aad13ae43b7db-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 230, cobyla, J = 2130.985 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447624 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447624 to 10.1,10.056481543492929 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.53413314547531 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.53413314547531 to 15,15.225107468049401 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049401 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.8333333333333335 to 2.5,7.011191691665153 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.011191691665153 to 5.2,9.56236003710535 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.56236003710535 to 7.4,11.64108980005662 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.64108980005662 to 10.1,14.192258145496814 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.192258145496814 to 12.6,16.554451057941442 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.554451057941442 to 15,18.981168725530956 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,18.981168725530956 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.333333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.666666666666667 to 2.5,11.105406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,11.105406851241803 to 5.2,13.502156031688608 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.502156031688608 to 7.4,15.436395624025185 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.436395624025185 to 10.1,17.82134815749151 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.82134815749151 to 12.6,20.237962931565605 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.237962931565605 to 15,22.87999568452953 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.87999568452953 to 17.8,26.517880562855165 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.517880562855165 to 20,30.166666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.5 to 2.5,14.735520487267914 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.735520487267914 to 5.2,17.227643313477692 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,17.227643313477692 to 7.4,19.258261912611584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.258261912611584 to 10.1,21.750384738821356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.750384738821356 to 12.6,24.085194167302372 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,24.085194167302372 to 15,26.62580404815282 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.62580404815282 to 17.8,30.2335157889159 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30.2335157889159 to 20,34 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15.333333333333334 to 2.5,18.635932646026482 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.635932646026482 to 5.2,21.02546498919882 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,21.02546498919882 to 7.4,22.97056417178096 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.97056417178096 to 10.1,25.38981487682626 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.38981487682626 to 12.6,27.867466478808637 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.867466478808637 to 15,30.558440801382734 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.558440801382734 to 17.8,34.222040254698044 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,34.222040254698044 to 20,37.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,19.166666666666668 to 2.5,22.344525024998486 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.344525024998486 to 5.2,24.895693370438682 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.895693370438682 to 7.4,26.97442313338995 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.97442313338995 to 10.1,29.525591478830147 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.525591478830147 to 12.6,31.88778439127477 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.88778439127477 to 15,34.31450205886429 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.31450205886429 to 17.8,37.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.833333333333336 to 20,41.666666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-330aad13ae43b7db-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 230, cobyla, J = 2130.985 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447624 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447624 to 10.1,10.056481543492929 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.53413314547531 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.53413314547531 to 15,15.225107468049401 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049401 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.8333333333333335 to 2.5,7.011191691665153 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.011191691665153 to 5.2,9.56236003710535 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.56236003710535 to 7.4,11.64108980005662 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.64108980005662 to 10.1,14.192258145496814 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.192258145496814 to 12.6,16.554451057941442 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.554451057941442 to 15,18.981168725530956 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,18.981168725530956 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.333333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.666666666666667 to 2.5,11.105406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,11.105406851241803 to 5.2,13.502156031688608 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.502156031688608 to 7.4,15.436395624025185 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.436395624025185 to 10.1,17.82134815749151 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.82134815749151 to 12.6,20.237962931565605 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.237962931565605 to 15,22.87999568452953 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.87999568452953 to 17.8,26.517880562855165 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.517880562855165 to 20,30.166666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.5 to 2.5,14.735520487267914 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.735520487267914 to 5.2,17.227643313477692 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,17.227643313477692 to 7.4,19.258261912611584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.258261912611584 to 10.1,21.750384738821356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.750384738821356 to 12.6,24.085194167302372 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,24.085194167302372 to 15,26.62580404815282 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.62580404815282 to 17.8,30.2335157889159 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30.2335157889159 to 20,34 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15.333333333333334 to 2.5,18.635932646026482 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.635932646026482 to 5.2,21.02546498919882 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,21.02546498919882 to 7.4,22.97056417178096 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.97056417178096 to 10.1,25.38981487682626 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.38981487682626 to 12.6,27.867466478808637 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.867466478808637 to 15,30.558440801382734 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.558440801382734 to 17.8,34.222040254698044 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,34.222040254698044 to 20,37.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,19.166666666666668 to 2.5,22.344525024998486 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.344525024998486 to 5.2,24.895693370438682 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.895693370438682 to 7.4,26.97442313338995 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.97442313338995 to 10.1,29.525591478830147 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.525591478830147 to 12.6,31.88778439127477 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.88778439127477 to 15,34.31450205886429 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.31450205886429 to 17.8,37.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.833333333333336 to 20,41.666666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-330aad13ae43b7db-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-488f84f70ab7fe68-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 235, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-488f84f70ab7fe68-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 235, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-488f84f70ab7fe68-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 235, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447624 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447624 to 10.1,10.056481543492929 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.9166666666666665 to 2.5,7.092547231334867 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.092547231334867 to 5.2,9.63444907512342 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.63444907512342 to 7.4,11.705628355247425 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.705628355247425 to 10.1,14.247530199035976 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.247530199035976 to 12.6,16.601143017358712 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.601143017358712 to 15,19.03287522588297 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03287522588297 to 17.8,22.564002291668768 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.564002291668768 to 20,26.416666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.833333333333333 to 2.5,11.272073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,11.272073517908469 to 5.2,13.668822698355276 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.668822698355276 to 7.4,15.60306229069185 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.60306229069185 to 10.1,17.988014824158178 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.988014824158178 to 12.6,20.40462959823227 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.40462959823227 to 15,23.046662351196193 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,23.046662351196193 to 17.8,26.684547229521833 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.684547229521833 to 20,30.333333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.75 to 2.5,14.985520487267914 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.985520487267914 to 5.2,17.477643313477692 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,17.477643313477692 to 7.4,19.508261912611584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.508261912611584 to 10.1,22.000384738821356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,22.000384738821356 to 12.6,24.335194167302372 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,24.335194167302372 to 15,26.87580404815282 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.87580404815282 to 17.8,30.4835157889159 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30.4835157889159 to 20,34.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15.666666666666666 to 2.5,18.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.969265979359815 to 5.2,21.358798322532152 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,21.358798322532152 to 7.4,23.303897505114296 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,23.303897505114296 to 10.1,25.723148210159593 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.723148210159593 to 12.6,28.20079981214197 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,28.20079981214197 to 15,30.891774134716066 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.891774134716066 to 17.8,34.55537358803137 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,34.55537358803137 to 20,38.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,19.583333333333332 to 2.5,22.759213898001533 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.759213898001533 to 5.2,25.30111574179008 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,25.30111574179008 to 7.4,27.37229502191409 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,27.37229502191409 to 10.1,29.914196865702642 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.914196865702642 to 12.6,32.26780968402537 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,32.26780968402537 to 15,34.69954189254964 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.69954189254964 to 17.8,38.23066895833543 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,38.23066895833543 to 20,42.083333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-488f84f70ab7fe68-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 235, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447624 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447624 to 10.1,10.056481543492929 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.9166666666666665 to 2.5,7.092547231334867 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.092547231334867 to 5.2,9.63444907512342 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.63444907512342 to 7.4,11.705628355247425 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.705628355247425 to 10.1,14.247530199035976 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.247530199035976 to 12.6,16.601143017358712 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.601143017358712 to 15,19.03287522588297 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03287522588297 to 17.8,22.564002291668768 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.564002291668768 to 20,26.416666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.833333333333333 to 2.5,11.272073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,11.272073517908469 to 5.2,13.668822698355276 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.668822698355276 to 7.4,15.60306229069185 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.60306229069185 to 10.1,17.988014824158178 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.988014824158178 to 12.6,20.40462959823227 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.40462959823227 to 15,23.046662351196193 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,23.046662351196193 to 17.8,26.684547229521833 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.684547229521833 to 20,30.333333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.75 to 2.5,14.985520487267914 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.985520487267914 to 5.2,17.477643313477692 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,17.477643313477692 to 7.4,19.508261912611584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.508261912611584 to 10.1,22.000384738821356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,22.000384738821356 to 12.6,24.335194167302372 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,24.335194167302372 to 15,26.87580404815282 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.87580404815282 to 17.8,30.4835157889159 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30.4835157889159 to 20,34.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15.666666666666666 to 2.5,18.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.969265979359815 to 5.2,21.358798322532152 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,21.358798322532152 to 7.4,23.303897505114296 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,23.303897505114296 to 10.1,25.723148210159593 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.723148210159593 to 12.6,28.20079981214197 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,28.20079981214197 to 15,30.891774134716066 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.891774134716066 to 17.8,34.55537358803137 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,34.55537358803137 to 20,38.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,19.583333333333332 to 2.5,22.759213898001533 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.759213898001533 to 5.2,25.30111574179008 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,25.30111574179008 to 7.4,27.37229502191409 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,27.37229502191409 to 10.1,29.914196865702642 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.914196865702642 to 12.6,32.26780968402537 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,32.26780968402537 to 15,34.69954189254964 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.69954189254964 to 17.8,38.23066895833543 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,38.23066895833543 to 20,42.083333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-488f84f70ab7fe68-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-cobyla-8af1b43f16820bd7-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 240, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-8af1b43f16820bd7-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 240, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-cobyla-8af1b43f16820bd7-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 240, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447624 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447624 to 10.1,10.056481543492929 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,4 to 2.5,7.175880564668201 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.175880564668201 to 5.2,9.717782408456753 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.717782408456753 to 7.4,11.788961688580759 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.788961688580759 to 10.1,14.33086353236931 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.33086353236931 to 12.6,16.684476350692044 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.684476350692044 to 15,19.116208559216307 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.116208559216307 to 17.8,22.6473356250021 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.6473356250021 to 20,26.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,8 to 2.5,11.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,11.438740184575135 to 5.2,13.835489365021942 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.835489365021942 to 7.4,15.769728957358518 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.769728957358518 to 10.1,18.154681490824842 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,18.154681490824842 to 12.6,20.571296264898937 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.571296264898937 to 15,23.21332901786286 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,23.21332901786286 to 17.8,26.851213896188497 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.851213896188497 to 20,30.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,12 to 2.5,15.235520487267914 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,15.235520487267914 to 5.2,17.727643313477692 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,17.727643313477692 to 7.4,19.758261912611584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.758261912611584 to 10.1,22.250384738821356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,22.250384738821356 to 12.6,24.585194167302372 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,24.585194167302372 to 15,27.12580404815282 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,27.12580404815282 to 17.8,30.7335157889159 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30.7335157889159 to 20,34.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,16 to 2.5,19.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,19.302599312693147 to 5.2,21.692131655865484 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,21.692131655865484 to 7.4,23.63723083844763 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,23.63723083844763 to 10.1,26.056481543492925 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,26.056481543492925 to 12.6,28.534133145475305 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,28.534133145475305 to 15,31.225107468049398 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,31.225107468049398 to 17.8,34.88870692136471 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,34.88870692136471 to 20,38.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,20 to 2.5,23.1758805646682 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,23.1758805646682 to 5.2,25.71778240845675 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,25.71778240845675 to 7.4,27.788961688580756 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,27.788961688580756 to 10.1,30.33086353236931 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,30.33086353236931 to 12.6,32.684476350692044 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,32.684476350692044 to 15,35.116208559216304 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,35.116208559216304 to 17.8,38.6473356250021 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,38.6473356250021 to 20,42.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-cobyla-8af1b43f16820bd7-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 240, cobyla, J = 2130.967 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:20]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2.5, graph 0 to 2.5, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 5.2, graph 0 to 5.2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 7.4, graph 0 to 7.4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10.1, graph 0 to 10.1, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12.6, graph 0 to 12.6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 15, graph 0 to 15, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 17.8, graph 0 to 17.8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2.5,3.3025993126931485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447624 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447624 to 10.1,10.056481543492929 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,4 to 2.5,7.175880564668201 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.175880564668201 to 5.2,9.717782408456753 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.717782408456753 to 7.4,11.788961688580759 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.788961688580759 to 10.1,14.33086353236931 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.33086353236931 to 12.6,16.684476350692044 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.684476350692044 to 15,19.116208559216307 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.116208559216307 to 17.8,22.6473356250021 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.6473356250021 to 20,26.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,8 to 2.5,11.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,11.438740184575135 to 5.2,13.835489365021942 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.835489365021942 to 7.4,15.769728957358518 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.769728957358518 to 10.1,18.154681490824842 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,18.154681490824842 to 12.6,20.571296264898937 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.571296264898937 to 15,23.21332901786286 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,23.21332901786286 to 17.8,26.851213896188497 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.851213896188497 to 20,30.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,12 to 2.5,15.235520487267914 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,15.235520487267914 to 5.2,17.727643313477692 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,17.727643313477692 to 7.4,19.758261912611584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.758261912611584 to 10.1,22.250384738821356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,22.250384738821356 to 12.6,24.585194167302372 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,24.585194167302372 to 15,27.12580404815282 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,27.12580404815282 to 17.8,30.7335157889159 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30.7335157889159 to 20,34.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,16 to 2.5,19.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,19.302599312693147 to 5.2,21.692131655865484 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,21.692131655865484 to 7.4,23.63723083844763 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,23.63723083844763 to 10.1,26.056481543492925 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,26.056481543492925 to 12.6,28.534133145475305 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,28.534133145475305 to 15,31.225107468049398 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,31.225107468049398 to 17.8,34.88870692136471 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,34.88870692136471 to 20,38.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,20 to 2.5,23.1758805646682 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,23.1758805646682 to 5.2,25.71778240845675 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,25.71778240845675 to 7.4,27.788961688580756 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,27.788961688580756 to 10.1,30.33086353236931 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,30.33086353236931 to 12.6,32.684476350692044 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,32.684476350692044 to 15,35.116208559216304 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,35.116208559216304 to 17.8,38.6473356250021 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,38.6473356250021 to 20,42.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-8af1b43f16820bd7-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

