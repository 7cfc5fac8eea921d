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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655866379 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655866379 to 7.4,7.637230838449318 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838449318 to 10.1,10.05648154349549 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349549 to 12.6,12.534133145478714 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145478714 to 15,15.225107468053855 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468053855 to 17.8,18.888706921370872 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921370872 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995847 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995847 to 5.2,9.387928000267465 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267465 to 7.4,11.598768303303597 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303597 to 10.1,14.312072311575214 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575214 to 12.6,16.824390837752638 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837752638 to 15,19.24200272548864 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.24200272548864 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824683 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824683 to 5.2,12.907694132547201 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547201 to 7.4,15.00081184928407 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.00081184928407 to 10.1,17.56963813800659 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.56963813800659 to 12.6,19.963973952090484 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.963973952090484 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083786 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083786 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.618874515459934 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.618874515459934 to 5.2,16.28534618128823 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.28534618128823 to 7.4,18.458026797889058 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889058 to 10.1,21.124498463717355 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717355 to 12.6,23.593453709854664 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.593453709854664 to 15,26.02923311491297 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.02923311491297 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.11405420899273 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.11405420899273 to 5.2,19.69991172158398 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.69991172158398 to 7.4,21.80690673184352 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.80690673184352 to 10.1,24.39276424443477 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.39276424443477 to 12.6,26.818417304253177 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.818417304253177 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.88612269400518 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.88612269400518 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.474623991995223 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.474623991995223 to 5.2,23.18792800026507 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.18792800026507 to 7.4,25.398768303299764 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303299764 to 10.1,28.112072311569612 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.112072311569612 to 12.6,30.624390837745395 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.624390837745395 to 15,33.04200272548006 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272548006 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655866379 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655866379 to 7.4,7.637230838449318 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838449318 to 10.1,10.05648154349549 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349549 to 12.6,12.534133145478714 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145478714 to 15,15.225107468053855 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468053855 to 17.8,18.888706921370872 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921370872 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995847 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995847 to 5.2,9.387928000267465 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267465 to 7.4,11.598768303303597 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303597 to 10.1,14.312072311575214 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575214 to 12.6,16.824390837752638 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837752638 to 15,19.24200272548864 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.24200272548864 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824683 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824683 to 5.2,12.907694132547201 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547201 to 7.4,15.00081184928407 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.00081184928407 to 10.1,17.56963813800659 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.56963813800659 to 12.6,19.963973952090484 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.963973952090484 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083786 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083786 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.618874515459934 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.618874515459934 to 5.2,16.28534618128823 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.28534618128823 to 7.4,18.458026797889058 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889058 to 10.1,21.124498463717355 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717355 to 12.6,23.593453709854664 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.593453709854664 to 15,26.02923311491297 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.02923311491297 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.11405420899273 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.11405420899273 to 5.2,19.69991172158398 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.69991172158398 to 7.4,21.80690673184352 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.80690673184352 to 10.1,24.39276424443477 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.39276424443477 to 12.6,26.818417304253177 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.818417304253177 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.88612269400518 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.88612269400518 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.474623991995223 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.474623991995223 to 5.2,23.18792800026507 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.18792800026507 to 7.4,25.398768303299764 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303299764 to 10.1,28.112072311569612 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.112072311569612 to 12.6,30.624390837745395 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.624390837745395 to 15,33.04200272548006 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272548006 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655867732 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655867732 to 7.4,7.637230838451873 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838451873 to 10.1,10.056481543499364 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543499364 to 12.6,12.534133145483834 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145483834 to 15,15.225107468060521 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468060521 to 17.8,18.888706921380102 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921380102 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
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
set object 19 rectangle from 5.2,12.966498476754287 to 7.4,15.02577267804575 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.02577267804575 to 10.1,17.55306374326709 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.55306374326709 to 12.6,19.93599952825618 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.93599952825618 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.00655412140517 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.00655412140517 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354059 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354059 to 5.2,16.4048561496018 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.4048561496018 to 7.4,18.557845227359223 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227359223 to 10.1,21.200150004606964 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004606964 to 12.6,23.64672850205858 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.64672850205858 to 15,26.09036276160401 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.09036276160401 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.30816901819818 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.30816901819818 to 5.2,19.850608586963467 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.850608586963467 to 7.4,21.922226013364817 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.922226013364817 to 10.1,24.46466558213011 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.46466558213011 to 12.6,26.8887339656168 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.8887339656168 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831971 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831971 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262956204 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262956204 to 5.2,23.41245070087278 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.41245070087278 to 7.4,25.60786283547147 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547147 to 10.1,28.302232273388043 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273388043 to 12.6,30.797018789977464 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.797018789977464 to 15,33.20608053950387 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053950387 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655867732 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655867732 to 7.4,7.637230838451873 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838451873 to 10.1,10.056481543499364 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543499364 to 12.6,12.534133145483834 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145483834 to 15,15.225107468060521 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468060521 to 17.8,18.888706921380102 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921380102 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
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
set object 19 rectangle from 5.2,12.966498476754287 to 7.4,15.02577267804575 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.02577267804575 to 10.1,17.55306374326709 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.55306374326709 to 12.6,19.93599952825618 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.93599952825618 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.00655412140517 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.00655412140517 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354059 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354059 to 5.2,16.4048561496018 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.4048561496018 to 7.4,18.557845227359223 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227359223 to 10.1,21.200150004606964 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004606964 to 12.6,23.64672850205858 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.64672850205858 to 15,26.09036276160401 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.09036276160401 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.30816901819818 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.30816901819818 to 5.2,19.850608586963467 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.850608586963467 to 7.4,21.922226013364817 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.922226013364817 to 10.1,24.46466558213011 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.46466558213011 to 12.6,26.8887339656168 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.8887339656168 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831971 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831971 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262956204 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262956204 to 5.2,23.41245070087278 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.41245070087278 to 7.4,25.60786283547147 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547147 to 10.1,28.302232273388043 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273388043 to 12.6,30.797018789977464 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.797018789977464 to 15,33.20608053950387 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053950387 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865731 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865731 to 7.4,7.637230838448096 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838448096 to 10.1,10.056481543493645 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543493645 to 12.6,12.534133145476254 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476254 to 15,15.225107468050634 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468050634 to 17.8,18.888706921366413 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921366413 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649283293263 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649283293263 to 5.2,9.452014983692287 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.452014983692287 to 7.4,11.620535184017417 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620535184017417 to 10.1,14.281900884416439 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900884416439 to 12.6,16.746128384785905 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128384785905 to 15,19.147508298572024 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298572024 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.05949505683975 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.05949505683975 to 7.4,15.052751498353324 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.052751498353324 to 10.1,17.499020767483614 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.499020767483614 to 12.6,19.890447985178813 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985178813 to 15,22.50016959947009 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.50016959947009 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664417051 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664417051 to 5.2,16.602038819036757 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.602038819036757 to 7.4,18.720104426504665 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.720104426504665 to 10.1,21.31954858112437 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.31954858112437 to 12.6,23.726441316883356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316883356 to 15,26.193461500848702 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500848702 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340472 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340472 to 5.2,20.092625185219294 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.092625185219294 to 7.4,22.0943221701576 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.0943221701576 to 10.1,24.55415953898699 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.55415953898699 to 12.6,27.006754202805208 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.006754202805208 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218674 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218674 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.12398261662657 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.12398261662657 to 5.2,23.78534831702552 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.78534831702552 to 7.4,25.95386851735059 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.95386851735059 to 10.1,28.615234217749535 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.615234217749535 to 12.6,31.079461718118928 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718118928 to 15,33.48084163190501 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190501 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865731 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865731 to 7.4,7.637230838448096 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838448096 to 10.1,10.056481543493645 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543493645 to 12.6,12.534133145476254 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476254 to 15,15.225107468050634 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468050634 to 17.8,18.888706921366413 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921366413 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649283293263 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649283293263 to 5.2,9.452014983692287 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.452014983692287 to 7.4,11.620535184017417 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620535184017417 to 10.1,14.281900884416439 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900884416439 to 12.6,16.746128384785905 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128384785905 to 15,19.147508298572024 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298572024 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.05949505683975 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.05949505683975 to 7.4,15.052751498353324 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.052751498353324 to 10.1,17.499020767483614 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.499020767483614 to 12.6,19.890447985178813 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985178813 to 15,22.50016959947009 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.50016959947009 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664417051 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664417051 to 5.2,16.602038819036757 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.602038819036757 to 7.4,18.720104426504665 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.720104426504665 to 10.1,21.31954858112437 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.31954858112437 to 12.6,23.726441316883356 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316883356 to 15,26.193461500848702 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500848702 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340472 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340472 to 5.2,20.092625185219294 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.092625185219294 to 7.4,22.0943221701576 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.0943221701576 to 10.1,24.55415953898699 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.55415953898699 to 12.6,27.006754202805208 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.006754202805208 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218674 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218674 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.12398261662657 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.12398261662657 to 5.2,23.78534831702552 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.78534831702552 to 7.4,25.95386851735059 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.95386851735059 to 10.1,28.615234217749535 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.615234217749535 to 12.6,31.079461718118928 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718118928 to 15,33.48084163190501 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190501 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447625 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447625 to 10.1,10.05648154349293 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349293 to 12.6,12.534133145475312 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475312 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.88870692136471 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136471 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340641 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340641 to 5.2,9.490088436042745 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042745 to 7.4,11.630231281503718 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.630231281503718 to 10.1,14.256770228205824 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.256770228205824 to 12.6,16.688750734411474 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734411474 to 15,19.090524150815376 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150815376 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355864 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355864 to 7.4,15.103062290693101 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.103062290693101 to 10.1,17.488014824160164 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.488014824160164 to 12.6,19.904629598234884 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.904629598234884 to 15,22.54666235119959 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.54666235119959 to 17.8,26.184547229526576 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.184547229526576 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.24376023851818 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.24376023851818 to 5.2,16.796819566505427 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566505427 to 7.4,18.877090130050593 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.877090130050593 to 10.1,21.430149458037842 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.430149458037842 to 12.6,23.79733619922545 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.79733619922545 to 15,26.298053061750533 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.298053061750533 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.358798322532966 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.358798322532966 to 7.4,22.303897505115835 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.303897505115835 to 10.1,24.72314821016193 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016193 to 12.6,27.20079981214507 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.20079981214507 to 15,29.891774134720105 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.891774134720105 to 17.8,33.55537358803697 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358803697 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.333333333333332 to 2.5,21.530216156007278 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.530216156007278 to 5.2,24.156755102709287 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.156755102709287 to 7.4,26.296897948170184 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.296897948170184 to 10.1,28.923436894872193 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.923436894872193 to 12.6,31.355417401077755 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447625 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447625 to 10.1,10.05648154349293 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349293 to 12.6,12.534133145475312 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475312 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.88870692136471 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136471 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340641 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340641 to 5.2,9.490088436042745 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042745 to 7.4,11.630231281503718 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.630231281503718 to 10.1,14.256770228205824 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.256770228205824 to 12.6,16.688750734411474 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734411474 to 15,19.090524150815376 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150815376 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355864 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355864 to 7.4,15.103062290693101 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.103062290693101 to 10.1,17.488014824160164 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.488014824160164 to 12.6,19.904629598234884 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.904629598234884 to 15,22.54666235119959 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.54666235119959 to 17.8,26.184547229526576 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.184547229526576 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.24376023851818 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.24376023851818 to 5.2,16.796819566505427 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566505427 to 7.4,18.877090130050593 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.877090130050593 to 10.1,21.430149458037842 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.430149458037842 to 12.6,23.79733619922545 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.79733619922545 to 15,26.298053061750533 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.298053061750533 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.358798322532966 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.358798322532966 to 7.4,22.303897505115835 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.303897505115835 to 10.1,24.72314821016193 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016193 to 12.6,27.20079981214507 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.20079981214507 to 15,29.891774134720105 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.891774134720105 to 17.8,33.55537358803697 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358803697 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,18.333333333333332 to 2.5,21.530216156007278 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.530216156007278 to 5.2,24.156755102709287 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.156755102709287 to 7.4,26.296897948170184 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.296897948170184 to 10.1,28.923436894872193 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.923436894872193 to 12.6,31.355417401077755 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865448 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865448 to 7.4,7.637230838447562 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447562 to 10.1,10.056481543492831 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492831 to 12.6,12.534133145475181 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475181 to 15,15.225107468049233 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049233 to 17.8,18.888706921364484 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364484 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.9369848877906275 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.9369848877906275 to 5.2,9.526823128493245 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493245 to 7.4,11.637061694991674 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694991674 to 10.1,14.226899935694293 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935694293 to 12.6,16.624898306715234 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306715234 to 15,19.03508986372825 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03508986372825 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365021989 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365021989 to 7.4,15.269728957358616 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358616 to 10.1,17.654681490825 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.654681490825 to 12.6,20.07129626489914 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.07129626489914 to 15,22.713329017863124 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017863124 to 17.8,26.351213896188863 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896188863 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878737 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878737 to 5.2,16.98929039780857 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.98929039780857 to 7.4,19.02847693908473 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.02847693908473 to 10.1,21.53111496701456 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.53111496701456 to 12.6,23.86997030701315 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.86997030701315 to 15,26.404107291542775 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291542775 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.69213165586617 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.69213165586617 to 7.4,22.63723083844893 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844893 to 10.1,25.0564815434949 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.0564815434949 to 12.6,27.53413314547792 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.53413314547792 to 15,30.22510746805281 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.22510746805281 to 17.8,33.888706921369426 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.888706921369426 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865448 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865448 to 7.4,7.637230838447562 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447562 to 10.1,10.056481543492831 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492831 to 12.6,12.534133145475181 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475181 to 15,15.225107468049233 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049233 to 17.8,18.888706921364484 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364484 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.9369848877906275 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.9369848877906275 to 5.2,9.526823128493245 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493245 to 7.4,11.637061694991674 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694991674 to 10.1,14.226899935694293 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935694293 to 12.6,16.624898306715234 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306715234 to 15,19.03508986372825 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.03508986372825 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365021989 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365021989 to 7.4,15.269728957358616 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358616 to 10.1,17.654681490825 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.654681490825 to 12.6,20.07129626489914 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.07129626489914 to 15,22.713329017863124 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017863124 to 17.8,26.351213896188863 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896188863 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878737 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878737 to 5.2,16.98929039780857 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.98929039780857 to 7.4,19.02847693908473 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.02847693908473 to 10.1,21.53111496701456 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.53111496701456 to 12.6,23.86997030701315 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.86997030701315 to 15,26.404107291542775 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291542775 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.69213165586617 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.69213165586617 to 7.4,22.63723083844893 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844893 to 10.1,25.0564815434949 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.0564815434949 to 12.6,27.53413314547792 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.53413314547792 to 15,30.22510746805281 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.22510746805281 to 17.8,33.888706921369426 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.888706921369426 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set output "fleet6-slsqp-4cb981d281af1fda-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 230, slsqp, J = 2130.985 J/kg"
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
plot "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-4cb981d281af1fda-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 230, slsqp, J = 2130.985 J/kg"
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
plot "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-slsqp-4cb981d281af1fda-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 230, slsqp, J = 2130.985 J/kg"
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
set object 9 rectangle from 0,3.8333333333333335 to 2.5,7.011191691658893 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.011191691658893 to 5.2,9.56236003707036 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.56236003707036 to 7.4,11.641089800031644 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.641089800031644 to 10.1,14.192258145484129 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.192258145484129 to 12.6,16.554451057940135 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.554451057940135 to 15,18.98116872553112 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,18.98116872553112 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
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
set object 41 rectangle from 0,19.166666666666668 to 2.5,22.34452502499847 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.34452502499847 to 5.2,24.895693370438593 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.895693370438593 to 7.4,26.9744231333898 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.9744231333898 to 10.1,29.52559147882992 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.52559147882992 to 12.6,31.887784391274476 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.887784391274476 to 15,34.314502058864065 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.314502058864065 to 17.8,37.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.833333333333336 to 20,41.666666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-4cb981d281af1fda-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 230, slsqp, J = 2130.985 J/kg"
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
set object 9 rectangle from 0,3.8333333333333335 to 2.5,7.011191691658893 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,7.011191691658893 to 5.2,9.56236003707036 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.56236003707036 to 7.4,11.641089800031644 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.641089800031644 to 10.1,14.192258145484129 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.192258145484129 to 12.6,16.554451057940135 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.554451057940135 to 15,18.98116872553112 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,18.98116872553112 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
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
set object 41 rectangle from 0,19.166666666666668 to 2.5,22.34452502499847 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,22.34452502499847 to 5.2,24.895693370438593 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,24.895693370438593 to 7.4,26.9744231333898 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,26.9744231333898 to 10.1,29.52559147882992 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,29.52559147882992 to 12.6,31.887784391274476 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.887784391274476 to 15,34.314502058864065 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,34.314502058864065 to 17.8,37.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,37.833333333333336 to 20,41.666666666666664 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-4cb981d281af1fda-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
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

