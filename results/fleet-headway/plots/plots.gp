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
set output "fleet6-slsqp-fa554aa27db55b32-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 207, slsqp, J = 2146.373 J/kg"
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
plot "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-fa554aa27db55b32-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 207, slsqp, J = 2146.373 J/kg"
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
plot "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-slsqp-fa554aa27db55b32-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 207, slsqp, J = 2146.373 J/kg"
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
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995897 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995897 to 5.2,9.387928000267657 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267657 to 7.4,11.598768303303903 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303903 to 10.1,14.312072311575662 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575662 to 12.6,16.824390837753217 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837753217 to 15,19.242002725489325 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.242002725489325 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824685 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824685 to 5.2,12.9076941325473 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.9076941325473 to 7.4,15.000811849284245 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849284245 to 10.1,17.56963813800686 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.56963813800686 to 12.6,19.96397395209082 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.96397395209082 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083786 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083786 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.61887451545998 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.61887451545998 to 5.2,16.285346181288443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181288443 to 7.4,18.458026797889413 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889413 to 10.1,21.124498463717874 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717874 to 12.6,23.59345370985534 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.59345370985534 to 15,26.029233114913712 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114913712 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992588 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992588 to 5.2,19.699911721582943 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.699911721582943 to 7.4,21.806906731841746 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.806906731841746 to 10.1,24.392764244432097 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.392764244432097 to 12.6,26.81841730425 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.81841730425 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.886122694005 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.886122694005 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.474623991996136 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.474623991996136 to 5.2,23.187928000268585 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.187928000268585 to 7.4,25.398768303305392 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303305392 to 10.1,28.112072311577837 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.112072311577837 to 12.6,30.624390837756028 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.624390837756028 to 15,33.04200272549266 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272549266 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.3 to 20,39.75 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-fa554aa27db55b32-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 207, slsqp, J = 2146.373 J/kg"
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
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995897 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995897 to 5.2,9.387928000267657 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267657 to 7.4,11.598768303303903 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303903 to 10.1,14.312072311575662 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575662 to 12.6,16.824390837753217 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837753217 to 15,19.242002725489325 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.242002725489325 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824685 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824685 to 5.2,12.9076941325473 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.9076941325473 to 7.4,15.000811849284245 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849284245 to 10.1,17.56963813800686 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.56963813800686 to 12.6,19.96397395209082 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.96397395209082 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083786 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083786 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.61887451545998 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.61887451545998 to 5.2,16.285346181288443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181288443 to 7.4,18.458026797889413 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.458026797889413 to 10.1,21.124498463717874 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.124498463717874 to 12.6,23.59345370985534 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.59345370985534 to 15,26.029233114913712 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114913712 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992588 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992588 to 5.2,19.699911721582943 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.699911721582943 to 7.4,21.806906731841746 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.806906731841746 to 10.1,24.392764244432097 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.392764244432097 to 12.6,26.81841730425 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.81841730425 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.886122694005 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.886122694005 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.474623991996136 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.474623991996136 to 5.2,23.187928000268585 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.187928000268585 to 7.4,25.398768303305392 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303305392 to 10.1,28.112072311577837 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.112072311577837 to 12.6,30.624390837756028 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.624390837756028 to 15,33.04200272549266 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272549266 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.3 to 20,39.75 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-fa554aa27db55b32-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865542 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865542 to 7.4,7.637230838447738 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447738 to 10.1,10.056481543493097 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543493097 to 12.6,12.534133145475545 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475545 to 15,15.225107468049695 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049695 to 17.8,18.888706921365124 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921365124 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5 to 2.5,6.718081262956379 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.718081262956379 to 5.2,9.412450700873467 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.412450700873467 to 7.4,11.607862835472572 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.607862835472572 to 10.1,14.30223227338966 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.30223227338966 to 12.6,16.797018789979557 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.797018789979557 to 15,19.206080539506317 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.206080539506317 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.966498476754285 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.966498476754285 to 7.4,15.025772678045746 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.025772678045746 to 10.1,17.553063743267085 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.553063743267085 to 12.6,19.935999528256172 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.935999528256172 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.00655412140517 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.00655412140517 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354107 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354107 to 5.2,16.40485614960205 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.40485614960205 to 7.4,18.557845227359632 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227359632 to 10.1,21.200150004607575 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004607575 to 12.6,23.646728502059375 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.646728502059375 to 15,26.09036276160487 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.09036276160487 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.308169018198175 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.308169018198175 to 5.2,19.85060858696344 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696344 to 7.4,21.922226013364764 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.922226013364764 to 10.1,24.464665582130024 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.464665582130024 to 12.6,26.888733965616712 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.888733965616712 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831971 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831971 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262956613 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262956613 to 5.2,23.412450700874395 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.412450700874395 to 7.4,25.60786283547407 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547407 to 10.1,28.302232273391848 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273391848 to 12.6,30.797018789982385 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.797018789982385 to 15,33.206080539509635 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.206080539509635 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865542 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865542 to 7.4,7.637230838447738 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447738 to 10.1,10.056481543493097 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543493097 to 12.6,12.534133145475545 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475545 to 15,15.225107468049695 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049695 to 17.8,18.888706921365124 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921365124 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.5 to 2.5,6.718081262956379 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.718081262956379 to 5.2,9.412450700873467 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.412450700873467 to 7.4,11.607862835472572 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.607862835472572 to 10.1,14.30223227338966 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.30223227338966 to 12.6,16.797018789979557 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.797018789979557 to 15,19.206080539506317 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.206080539506317 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.966498476754285 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.966498476754285 to 7.4,15.025772678045746 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.025772678045746 to 10.1,17.553063743267085 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.553063743267085 to 12.6,19.935999528256172 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.935999528256172 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.00655412140517 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.00655412140517 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354107 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354107 to 5.2,16.40485614960205 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.40485614960205 to 7.4,18.557845227359632 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.557845227359632 to 10.1,21.200150004607575 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004607575 to 12.6,23.646728502059375 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.646728502059375 to 15,26.09036276160487 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.09036276160487 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.308169018198175 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.308169018198175 to 5.2,19.85060858696344 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696344 to 7.4,21.922226013364764 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.922226013364764 to 10.1,24.464665582130024 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.464665582130024 to 12.6,26.888733965616712 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.888733965616712 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831971 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831971 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.718081262956613 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.718081262956613 to 5.2,23.412450700874395 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.412450700874395 to 7.4,25.60786283547407 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.60786283547407 to 10.1,28.302232273391848 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.302232273391848 to 12.6,30.797018789982385 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.797018789982385 to 15,33.206080539509635 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.206080539509635 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649121657912 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649121657912 to 5.2,9.45201430647901 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.45201430647901 to 7.4,11.620534675859563 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620534675859563 to 10.1,14.281900583735709 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900583735709 to 12.6,16.746128276213625 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128276213625 to 15,19.147508298571626 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298571626 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839204 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839204 to 7.4,15.052751498352249 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.052751498352249 to 10.1,17.4990207674819 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.4990207674819 to 12.6,19.890447985177072 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985177072 to 15,22.500169599468357 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500169599468357 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664417172 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664417172 to 5.2,16.602038819037443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.602038819037443 to 7.4,18.72010442650581 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.72010442650581 to 10.1,21.319548581126078 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581126078 to 12.6,23.726441316885584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316885584 to 15,26.193461500851033 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500851033 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340462 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340462 to 5.2,20.092625185219124 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.092625185219124 to 7.4,22.09432217015729 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.09432217015729 to 10.1,24.554159538986532 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.554159538986532 to 12.6,27.006754202804743 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.006754202804743 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.12398261662657 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.12398261662657 to 5.2,23.785348317025505 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.785348317025505 to 7.4,25.95386851735056 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.95386851735056 to 10.1,28.6152342177495 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.6152342177495 to 12.6,31.079461718118882 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718118882 to 15,33.48084163190496 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190496 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649121657912 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649121657912 to 5.2,9.45201430647901 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.45201430647901 to 7.4,11.620534675859563 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620534675859563 to 10.1,14.281900583735709 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900583735709 to 12.6,16.746128276213625 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.746128276213625 to 15,19.147508298571626 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298571626 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839204 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839204 to 7.4,15.052751498352249 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.052751498352249 to 10.1,17.4990207674819 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.4990207674819 to 12.6,19.890447985177072 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985177072 to 15,22.500169599468357 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500169599468357 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664417172 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664417172 to 5.2,16.602038819037443 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.602038819037443 to 7.4,18.72010442650581 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.72010442650581 to 10.1,21.319548581126078 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581126078 to 12.6,23.726441316885584 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316885584 to 15,26.193461500851033 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500851033 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340462 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340462 to 5.2,20.092625185219124 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.092625185219124 to 7.4,22.09432217015729 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.09432217015729 to 10.1,24.554159538986532 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.554159538986532 to 12.6,27.006754202804743 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.006754202804743 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.12398261662657 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.12398261662657 to 5.2,23.785348317025505 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.785348317025505 to 7.4,25.95386851735056 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.95386851735056 to 10.1,28.6152342177495 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.6152342177495 to 12.6,31.079461718118882 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718118882 to 15,33.48084163190496 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190496 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865517 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865517 to 7.4,7.637230838447692 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447692 to 10.1,10.05648154349303 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349303 to 12.6,12.534133145475444 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475444 to 15,15.225107468049579 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049579 to 17.8,18.88870692136496 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136496 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340747 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340747 to 5.2,9.490088436043226 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436043226 to 7.4,11.630231281504503 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.630231281504503 to 10.1,14.25677022820698 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.25677022820698 to 12.6,16.688750734412977 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734412977 to 15,19.090524150817043 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150817043 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355285 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355285 to 7.4,15.10306229069187 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.10306229069187 to 10.1,17.4880148241582 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.4880148241582 to 12.6,19.904629598232304 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.904629598232304 to 15,22.546662351196236 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.546662351196236 to 17.8,26.1845472295219 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.1845472295219 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.243760238518242 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.243760238518242 to 5.2,16.796819566505867 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566505867 to 7.4,18.877090130051343 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.877090130051343 to 10.1,21.43014945803897 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.43014945803897 to 12.6,23.79733619922683 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.79733619922683 to 15,26.29805306175152 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.29805306175152 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.35879832253467 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.35879832253467 to 7.4,22.30389750511905 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.30389750511905 to 10.1,24.72314821016681 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016681 to 12.6,27.200799812151548 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812151548 to 15,29.891774134728568 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.891774134728568 to 17.8,33.55537358804869 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358804869 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865517 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865517 to 7.4,7.637230838447692 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447692 to 10.1,10.05648154349303 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349303 to 12.6,12.534133145475444 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475444 to 15,15.225107468049579 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049579 to 17.8,18.88870692136496 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136496 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.863549489340747 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.863549489340747 to 5.2,9.490088436043226 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436043226 to 7.4,11.630231281504503 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.630231281504503 to 10.1,14.25677022820698 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.25677022820698 to 12.6,16.688750734412977 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734412977 to 15,19.090524150817043 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150817043 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.166666666666668 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.333333333333333 to 2.5,10.772073517908469 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.772073517908469 to 5.2,13.168822698355285 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.168822698355285 to 7.4,15.10306229069187 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.10306229069187 to 10.1,17.4880148241582 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.4880148241582 to 12.6,19.904629598232304 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.904629598232304 to 15,22.546662351196236 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.546662351196236 to 17.8,26.1845472295219 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.1845472295219 to 20,29.833333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11 to 2.5,14.243760238518242 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.243760238518242 to 5.2,16.796819566505867 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.796819566505867 to 7.4,18.877090130051343 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.877090130051343 to 10.1,21.43014945803897 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.43014945803897 to 12.6,23.79733619922683 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.79733619922683 to 15,26.29805306175152 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.29805306175152 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.35879832253467 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.35879832253467 to 7.4,22.30389750511905 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.30389750511905 to 10.1,24.72314821016681 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016681 to 12.6,27.200799812151548 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812151548 to 15,29.891774134728568 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.891774134728568 to 17.8,33.55537358804869 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.55537358804869 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447625 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447625 to 10.1,10.05648154349293 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349293 to 12.6,12.534133145475307 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475307 to 15,15.225107468049405 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049405 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887790663 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887790663 to 5.2,9.526823128493422 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493422 to 7.4,11.637061694991965 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694991965 to 10.1,14.226899935694727 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935694727 to 12.6,16.6248983067158 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.6248983067158 to 15,19.035089863728864 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.035089863728864 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365022177 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365022177 to 7.4,15.269728957359014 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957359014 to 10.1,17.65468149082563 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.65468149082563 to 12.6,20.07129626489997 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.07129626489997 to 15,22.713329017864208 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017864208 to 17.8,26.351213896190384 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896190384 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878735 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878735 to 5.2,16.98929039780854 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.98929039780854 to 7.4,19.028476939084673 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.028476939084673 to 10.1,21.531114967014478 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.531114967014478 to 12.6,23.869970307013045 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.869970307013045 to 15,26.404107291542672 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291542672 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.6921316558659 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.6921316558659 to 7.4,22.63723083844841 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844841 to 10.1,25.05648154349412 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.05648154349412 to 12.6,27.53413314547689 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.53413314547689 to 15,30.22510746805146 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.22510746805146 to 17.8,33.88870692136756 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.88870692136756 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865482 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865482 to 7.4,7.637230838447625 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838447625 to 10.1,10.05648154349293 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.05648154349293 to 12.6,12.534133145475307 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475307 to 15,15.225107468049405 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049405 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364708 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887790663 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887790663 to 5.2,9.526823128493422 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128493422 to 7.4,11.637061694991965 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694991965 to 10.1,14.226899935694727 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935694727 to 12.6,16.6248983067158 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.6248983067158 to 15,19.035089863728864 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.035089863728864 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365022177 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365022177 to 7.4,15.269728957359014 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957359014 to 10.1,17.65468149082563 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.65468149082563 to 12.6,20.07129626489997 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.07129626489997 to 15,22.713329017864208 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.713329017864208 to 17.8,26.351213896190384 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896190384 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878735 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878735 to 5.2,16.98929039780854 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.98929039780854 to 7.4,19.028476939084673 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.028476939084673 to 10.1,21.531114967014478 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.531114967014478 to 12.6,23.869970307013045 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.869970307013045 to 15,26.404107291542672 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291542672 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.6921316558659 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.6921316558659 to 7.4,22.63723083844841 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.63723083844841 to 10.1,25.05648154349412 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.05648154349412 to 12.6,27.53413314547689 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.53413314547689 to 15,30.22510746805146 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.22510746805146 to 17.8,33.88870692136756 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.88870692136756 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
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
set object 5 rectangle from 10.1,10.056481543492929 to 12.6,12.534133145475305 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145475305 to 15,15.2251074680494 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.2251074680494 to 17.8,18.888706921364708 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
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

