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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865485 to 7.4,7.637230838447634 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447634 to 10.1,10.056481543492945 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492945 to 12.6,12.534133145475327 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475327 to 15,15.225107468049424 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049424 to 17.8,18.888706921364747 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364747 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995646 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995646 to 5.2,9.387928000266694 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000266694 to 7.4,11.598768303302359 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303302359 to 10.1,14.312072311573408 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311573408 to 12.6,16.8243908377503 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.8243908377503 to 15,19.242002725485875 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.242002725485875 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824687 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824687 to 5.2,12.907694132547313 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547313 to 7.4,15.000811849284267 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849284267 to 10.1,17.56963813800689 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.56963813800689 to 12.6,19.96397395209085 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.96397395209085 to 15,22.500016666666696 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666696 to 17.8,25.9600896280838 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.9600896280838 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.61887451545998 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.61887451545998 to 5.2,16.285346181288443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181288443 to 7.4,18.458026797889413 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889413 to 10.1,21.124498463717874 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717874 to 12.6,23.59345370985534 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.59345370985534 to 15,26.029233114913723 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114913723 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992556 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992556 to 5.2,19.699911721582716 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.699911721582716 to 7.4,21.80690673184136 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.80690673184136 to 10.1,24.39276424443152 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.39276424443152 to 12.6,26.8184173042493 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.8184173042493 to 15,29.400016666666684 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666684 to 17.8,32.88612269400501 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.88612269400501 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.47462399199674 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.47462399199674 to 5.2,23.187928000270894 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.187928000270894 to 7.4,25.39876830330909 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.39876830330909 to 10.1,28.11207231158324 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.11207231158324 to 12.6,30.62439083776301 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.62439083776301 to 15,33.04200272550092 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272550092 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865485 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865485 to 7.4,7.637230838447634 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447634 to 10.1,10.056481543492945 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492945 to 12.6,12.534133145475327 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475327 to 15,15.225107468049424 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049424 to 17.8,18.888706921364747 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364747 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995646 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995646 to 5.2,9.387928000266694 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000266694 to 7.4,11.598768303302359 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303302359 to 10.1,14.312072311573408 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311573408 to 12.6,16.8243908377503 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.8243908377503 to 15,19.242002725485875 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.242002725485875 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824687 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824687 to 5.2,12.907694132547313 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547313 to 7.4,15.000811849284267 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849284267 to 10.1,17.56963813800689 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.56963813800689 to 12.6,19.96397395209085 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.96397395209085 to 15,22.500016666666696 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666696 to 17.8,25.9600896280838 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.9600896280838 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.61887451545998 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.61887451545998 to 5.2,16.285346181288443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181288443 to 7.4,18.458026797889413 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889413 to 10.1,21.124498463717874 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717874 to 12.6,23.59345370985534 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.59345370985534 to 15,26.029233114913723 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114913723 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992556 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992556 to 5.2,19.699911721582716 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.699911721582716 to 7.4,21.80690673184136 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.80690673184136 to 10.1,24.39276424443152 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.39276424443152 to 12.6,26.8184173042493 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.8184173042493 to 15,29.400016666666684 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666684 to 17.8,32.88612269400501 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.88612269400501 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.47462399199674 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.47462399199674 to 5.2,23.187928000270894 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.187928000270894 to 7.4,25.39876830330909 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.39876830330909 to 10.1,28.11207231158324 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.11207231158324 to 12.6,30.62439083776301 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.62439083776301 to 15,33.04200272550092 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272550092 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655866727 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655866727 to 7.4,7.637230838449976 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838449976 to 10.1,10.056481543496492 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543496492 to 12.6,12.534133145480043 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145480043 to 15,15.22510746805558 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.22510746805558 to 17.8,18.888706921373274 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921373274 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5 to 2.5,6.7180812629563365 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.7180812629563365 to 5.2,9.412450700873304 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.412450700873304 to 7.4,11.607862835472314 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.607862835472314 to 10.1,14.302232273389281 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.302232273389281 to 12.6,16.797018789979067 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.797018789979067 to 15,19.20608053950575 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.20608053950575 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.9664984767543 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.9664984767543 to 7.4,15.02577267804577 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.02577267804577 to 10.1,17.55306374326712 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.55306374326712 to 12.6,19.93599952825622 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.93599952825622 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.006554121405163 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.006554121405163 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354118 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354118 to 5.2,16.404856149602104 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.404856149602104 to 7.4,18.557845227359724 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227359724 to 10.1,21.20015000460771 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.20015000460771 to 12.6,23.64672850205955 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.64672850205955 to 15,26.090362761605057 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.090362761605057 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.30816901819824 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.30816901819824 to 5.2,19.85060858696408 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696408 to 7.4,21.92222601336587 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.92222601336587 to 10.1,24.46466558213171 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.46466558213171 to 12.6,26.888733965618528 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.888733965618528 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.033873718319526 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.033873718319526 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262956375 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262956375 to 5.2,23.412450700873453 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.412450700873453 to 7.4,25.60786283547255 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547255 to 10.1,28.302232273389624 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273389624 to 12.6,30.79701878997951 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.79701878997951 to 15,33.20608053950627 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053950627 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655866727 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655866727 to 7.4,7.637230838449976 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838449976 to 10.1,10.056481543496492 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543496492 to 12.6,12.534133145480043 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145480043 to 15,15.22510746805558 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.22510746805558 to 17.8,18.888706921373274 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921373274 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5 to 2.5,6.7180812629563365 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.7180812629563365 to 5.2,9.412450700873304 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.412450700873304 to 7.4,11.607862835472314 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.607862835472314 to 10.1,14.302232273389281 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.302232273389281 to 12.6,16.797018789979067 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.797018789979067 to 15,19.20608053950575 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.20608053950575 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.9664984767543 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.9664984767543 to 7.4,15.02577267804577 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.02577267804577 to 10.1,17.55306374326712 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.55306374326712 to 12.6,19.93599952825622 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.93599952825622 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.006554121405163 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.006554121405163 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354118 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354118 to 5.2,16.404856149602104 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.404856149602104 to 7.4,18.557845227359724 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227359724 to 10.1,21.20015000460771 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.20015000460771 to 12.6,23.64672850205955 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.64672850205955 to 15,26.090362761605057 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.090362761605057 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.30816901819824 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.30816901819824 to 5.2,19.85060858696408 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696408 to 7.4,21.92222601336587 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.92222601336587 to 10.1,24.46466558213171 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.46466558213171 to 12.6,26.888733965618528 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.888733965618528 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.033873718319526 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.033873718319526 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262956375 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262956375 to 5.2,23.412450700873453 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.412450700873453 to 7.4,25.60786283547255 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547255 to 10.1,28.302232273389624 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273389624 to 12.6,30.79701878997951 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.79701878997951 to 15,33.20608053950627 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053950627 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.5 to 20,40 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-afbdff8eb6bca84b-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-slsqp-356071892b9985e0-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 215, slsqp, J = 2135.998 J/kg"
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
plot "fleet6-slsqp-356071892b9985e0-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-356071892b9985e0-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-356071892b9985e0-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 215, slsqp, J = 2135.998 J/kg"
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
plot "fleet6-slsqp-356071892b9985e0-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-356071892b9985e0-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-356071892b9985e0-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-slsqp-356071892b9985e0-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 215, slsqp, J = 2135.998 J/kg"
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
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790648929225823 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790648929225823 to 5.2,9.45201350023305 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.45201350023305 to 7.4,11.62053407087963 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.62053407087963 to 10.1,14.281900225764682 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900225764682 to 12.6,16.746128146954547 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128146954547 to 15,19.147508298571367 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298571367 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839433 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839433 to 7.4,15.0527514983527 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.0527514983527 to 10.1,17.499020767482616 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.499020767482616 to 12.6,19.890447985177836 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985177836 to 15,22.500169599469153 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500169599469153 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.00259466441699 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.00259466441699 to 5.2,16.60203881903639 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.60203881903639 to 7.4,18.720104426504054 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.720104426504054 to 10.1,21.319548581123456 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581123456 to 12.6,23.726441316882166 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316882166 to 15,26.193461500847466 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500847466 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340462 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340462 to 5.2,20.092625185219124 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.092625185219124 to 7.4,22.09432217015729 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.09432217015729 to 10.1,24.554159538986532 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.554159538986532 to 12.6,27.00675420280474 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.00675420280474 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.123982616626776 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.123982616626776 to 5.2,23.785348317026372 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.785348317026372 to 7.4,25.953868517351967 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.953868517351967 to 10.1,28.61523421775156 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.61523421775156 to 12.6,31.079461718121554 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718121554 to 15,33.48084163190801 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190801 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.833333333333336 to 20,40.416666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-356071892b9985e0-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-356071892b9985e0-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 215, slsqp, J = 2135.998 J/kg"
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
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790648929225823 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790648929225823 to 5.2,9.45201350023305 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.45201350023305 to 7.4,11.62053407087963 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.62053407087963 to 10.1,14.281900225764682 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900225764682 to 12.6,16.746128146954547 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128146954547 to 15,19.147508298571367 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298571367 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839433 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839433 to 7.4,15.0527514983527 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.0527514983527 to 10.1,17.499020767482616 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.499020767482616 to 12.6,19.890447985177836 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985177836 to 15,22.500169599469153 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500169599469153 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.00259466441699 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.00259466441699 to 5.2,16.60203881903639 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.60203881903639 to 7.4,18.720104426504054 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.720104426504054 to 10.1,21.319548581123456 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581123456 to 12.6,23.726441316882166 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316882166 to 15,26.193461500847466 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500847466 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340462 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340462 to 5.2,20.092625185219124 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.092625185219124 to 7.4,22.09432217015729 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.09432217015729 to 10.1,24.554159538986532 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.554159538986532 to 12.6,27.00675420280474 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.00675420280474 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.123982616626776 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.123982616626776 to 5.2,23.785348317026372 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.785348317026372 to 7.4,25.953868517351967 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.953868517351967 to 10.1,28.61523421775156 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.61523421775156 to 12.6,31.079461718121554 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718121554 to 15,33.48084163190801 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190801 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.833333333333336 to 20,40.416666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-356071892b9985e0-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-356071892b9985e0-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865878 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865878 to 7.4,7.637230838448373 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838448373 to 10.1,10.05648154349406 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349406 to 12.6,12.534133145476808 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476808 to 15,15.22510746805136 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.22510746805136 to 17.8,18.888706921367426 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921367426 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340614 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340614 to 5.2,9.490088436042623 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042623 to 7.4,11.63023128150352 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.63023128150352 to 10.1,14.25677022820553 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.25677022820553 to 12.6,16.688750734411094 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734411094 to 15,19.090524150814954 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150814954 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355276 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355276 to 7.4,15.10306229069185 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.10306229069185 to 10.1,17.488014824158174 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.488014824158174 to 12.6,19.904629598232265 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.904629598232265 to 15,22.54666235119619 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.54666235119619 to 17.8,26.18454722952183 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.18454722952183 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.243760238518265 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.243760238518265 to 5.2,16.796819566506016 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566506016 to 7.4,18.877090130051595 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.877090130051595 to 10.1,21.430149458039345 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.430149458039345 to 12.6,23.797336199227306 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.797336199227306 to 15,26.29805306175201 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.29805306175201 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.358798322533517 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.358798322533517 to 7.4,22.303897505116872 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.303897505116872 to 10.1,24.72314821016342 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016342 to 12.6,27.200799812146872 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812146872 to 15,29.89177413472229 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.89177413472229 to 17.8,33.55537358803978 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358803978 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.333333333333332 to 2.5,21.530216156007278 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.530216156007278 to 5.2,24.156755102709287 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.156755102709287 to 7.4,26.296897948170184 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.296897948170184 to 10.1,28.923436894872193 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.923436894872193 to 12.6,31.355417401077755 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.355417401077755 to 15,33.75719081748162 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.75719081748162 to 17.8,37.166666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865878 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865878 to 7.4,7.637230838448373 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838448373 to 10.1,10.05648154349406 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349406 to 12.6,12.534133145476808 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476808 to 15,15.22510746805136 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.22510746805136 to 17.8,18.888706921367426 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921367426 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340614 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340614 to 5.2,9.490088436042623 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042623 to 7.4,11.63023128150352 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.63023128150352 to 10.1,14.25677022820553 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.25677022820553 to 12.6,16.688750734411094 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734411094 to 15,19.090524150814954 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150814954 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355276 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355276 to 7.4,15.10306229069185 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.10306229069185 to 10.1,17.488014824158174 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.488014824158174 to 12.6,19.904629598232265 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.904629598232265 to 15,22.54666235119619 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.54666235119619 to 17.8,26.18454722952183 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.18454722952183 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.243760238518265 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.243760238518265 to 5.2,16.796819566506016 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566506016 to 7.4,18.877090130051595 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.877090130051595 to 10.1,21.430149458039345 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.430149458039345 to 12.6,23.797336199227306 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.797336199227306 to 15,26.29805306175201 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.29805306175201 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.358798322533517 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.358798322533517 to 7.4,22.303897505116872 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.303897505116872 to 10.1,24.72314821016342 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016342 to 12.6,27.200799812146872 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812146872 to 15,29.89177413472229 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.89177413472229 to 17.8,33.55537358803978 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358803978 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.333333333333332 to 2.5,21.530216156007278 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.530216156007278 to 5.2,24.156755102709287 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.156755102709287 to 7.4,26.296897948170184 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.296897948170184 to 10.1,28.923436894872193 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.923436894872193 to 12.6,31.355417401077755 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.355417401077755 to 15,33.75719081748162 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.75719081748162 to 17.8,37.166666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865674 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865674 to 7.4,7.637230838447986 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447986 to 10.1,10.056481543493478 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543493478 to 12.6,12.534133145476032 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476032 to 15,15.22510746805035 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.22510746805035 to 17.8,18.888706921366015 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921366015 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887790656 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887790656 to 5.2,9.526823128493387 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493387 to 7.4,11.637061694991909 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694991909 to 10.1,14.22689993569464 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.22689993569464 to 12.6,16.624898306715686 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306715686 to 15,19.03508986372877 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03508986372877 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.33548936502184 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.33548936502184 to 7.4,15.269728957358302 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358302 to 10.1,17.65468149082449 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.65468149082449 to 12.6,20.07129626489847 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.07129626489847 to 15,22.713329017862257 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017862257 to 17.8,26.351213896187666 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896187666 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878545 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878545 to 5.2,16.989290397806677 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.989290397806677 to 7.4,19.02847693908145 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.02847693908145 to 10.1,21.53111496700959 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.53111496700959 to 12.6,23.869970307007087 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.869970307007087 to 15,26.404107291536477 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291536477 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.69213165586551 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.69213165586551 to 7.4,22.63723083844768 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844768 to 10.1,25.05648154349301 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.05648154349301 to 12.6,27.53413314547542 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.53413314547542 to 15,30.225107468049554 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.225107468049554 to 17.8,33.888706921364914 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.888706921364914 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.75 to 2.5,21.936984887790654 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.936984887790654 to 5.2,24.526823128493387 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.526823128493387 to 7.4,26.63706169499191 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.63706169499191 to 10.1,29.22689993569464 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.22689993569464 to 12.6,31.62489830671569 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.62489830671569 to 15,34.03508986372877 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.03508986372877 to 17.8,37.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865674 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865674 to 7.4,7.637230838447986 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447986 to 10.1,10.056481543493478 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543493478 to 12.6,12.534133145476032 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476032 to 15,15.22510746805035 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.22510746805035 to 17.8,18.888706921366015 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921366015 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887790656 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887790656 to 5.2,9.526823128493387 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493387 to 7.4,11.637061694991909 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694991909 to 10.1,14.22689993569464 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.22689993569464 to 12.6,16.624898306715686 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306715686 to 15,19.03508986372877 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03508986372877 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.33548936502184 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.33548936502184 to 7.4,15.269728957358302 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358302 to 10.1,17.65468149082449 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.65468149082449 to 12.6,20.07129626489847 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.07129626489847 to 15,22.713329017862257 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017862257 to 17.8,26.351213896187666 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896187666 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878545 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878545 to 5.2,16.989290397806677 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.989290397806677 to 7.4,19.02847693908145 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.02847693908145 to 10.1,21.53111496700959 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.53111496700959 to 12.6,23.869970307007087 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.869970307007087 to 15,26.404107291536477 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291536477 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.69213165586551 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.69213165586551 to 7.4,22.63723083844768 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844768 to 10.1,25.05648154349301 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.05648154349301 to 12.6,27.53413314547542 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.53413314547542 to 15,30.225107468049554 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.225107468049554 to 17.8,33.888706921364914 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.888706921364914 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.75 to 2.5,21.936984887790654 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.936984887790654 to 5.2,24.526823128493387 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.526823128493387 to 7.4,26.63706169499191 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.63706169499191 to 10.1,29.22689993569464 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.22689993569464 to 12.6,31.62489830671569 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.62489830671569 to 15,34.03508986372877 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.03508986372877 to 17.8,37.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.8333333333333335 to 2.5,7.011191691665137 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.011191691665137 to 5.2,9.562360037105258 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.562360037105258 to 7.4,11.641089800056466 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.641089800056466 to 10.1,14.192258145496586 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.192258145496586 to 12.6,16.55445105794114 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.55445105794114 to 15,18.98116872553073 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,18.98116872553073 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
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
set object 41 rectangle from 0,19.166666666666668 to 2.5,22.344525024998468 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.344525024998468 to 5.2,24.89569337043859 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.89569337043859 to 7.4,26.9744231333898 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.9744231333898 to 10.1,29.52559147882992 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.52559147882992 to 12.6,31.887784391274472 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.887784391274472 to 15,34.314502058864065 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.314502058864065 to 17.8,37.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.8333333333333335 to 2.5,7.011191691665137 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.011191691665137 to 5.2,9.562360037105258 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.562360037105258 to 7.4,11.641089800056466 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.641089800056466 to 10.1,14.192258145496586 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.192258145496586 to 12.6,16.55445105794114 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.55445105794114 to 15,18.98116872553073 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,18.98116872553073 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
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
set object 41 rectangle from 0,19.166666666666668 to 2.5,22.344525024998468 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.344525024998468 to 5.2,24.89569337043859 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.89569337043859 to 7.4,26.9744231333898 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.9744231333898 to 10.1,29.52559147882992 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.52559147882992 to 12.6,31.887784391274472 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.887784391274472 to 15,34.314502058864065 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.314502058864065 to 17.8,37.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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

