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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865484 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865484 to 7.4,7.63723083844763 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.63723083844763 to 10.1,10.056481543492932 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492932 to 12.6,12.53413314547532 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.53413314547532 to 15,15.225107468049423 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049423 to 17.8,18.888706921364733 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364733 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995886 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995886 to 5.2,9.387928000267607 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267607 to 7.4,11.598768303303824 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303824 to 10.1,14.312072311575546 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575546 to 12.6,16.824390837753064 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837753064 to 15,19.242002725489147 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.242002725489147 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824687 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824687 to 5.2,12.907694132547313 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547313 to 7.4,15.000811849284268 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849284268 to 10.1,17.569638138006894 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.569638138006894 to 12.6,19.963973952090853 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.963973952090853 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083782 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083782 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.618874515460297 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.618874515460297 to 5.2,16.285346181289924 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181289924 to 7.4,18.45802679789184 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.45802679789184 to 10.1,21.12449846372147 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.12449846372147 to 12.6,23.593453709860015 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.593453709860015 to 15,26.029233114918885 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114918885 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992933 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992933 to 5.2,19.69991172158549 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.69991172158549 to 7.4,21.80690673184609 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.80690673184609 to 10.1,24.39276424443865 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.39276424443865 to 12.6,26.818417304257444 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.818417304257444 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.8861226940039 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.8861226940039 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.474623991995998 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.474623991995998 to 5.2,23.18792800026803 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.18792800026803 to 7.4,25.398768303304504 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303304504 to 10.1,28.11207231157654 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.11207231157654 to 12.6,30.62439083775435 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.62439083775435 to 15,33.04200272549067 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272549067 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865484 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865484 to 7.4,7.63723083844763 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.63723083844763 to 10.1,10.056481543492932 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543492932 to 12.6,12.53413314547532 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.53413314547532 to 15,15.225107468049423 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468049423 to 17.8,18.888706921364733 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921364733 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.45 to 2.5,6.674623991995886 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.674623991995886 to 5.2,9.387928000267607 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.387928000267607 to 7.4,11.598768303303824 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.598768303303824 to 10.1,14.312072311575546 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.312072311575546 to 12.6,16.824390837753064 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.824390837753064 to 15,19.242002725489147 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.242002725489147 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,25.95 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,6.9 to 2.5,10.338867843824687 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.338867843824687 to 5.2,12.907694132547313 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.907694132547313 to 7.4,15.000811849284268 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.000811849284268 to 10.1,17.569638138006894 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.569638138006894 to 12.6,19.963973952090853 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.963973952090853 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,25.960089628083782 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,25.960089628083782 to 20,29.4 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.35 to 2.5,13.618874515460297 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.618874515460297 to 5.2,16.285346181289924 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.285346181289924 to 7.4,18.45802679789184 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.45802679789184 to 10.1,21.12449846372147 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.12449846372147 to 12.6,23.593453709860015 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.593453709860015 to 15,26.029233114918885 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.029233114918885 to 17.8,29.4 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.4 to 20,32.85 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,13.8 to 2.5,17.114054208992933 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.114054208992933 to 5.2,19.69991172158549 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.69991172158549 to 7.4,21.80690673184609 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.80690673184609 to 10.1,24.39276424443865 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.39276424443865 to 12.6,26.818417304257444 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.818417304257444 to 15,29.400016666666666 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.400016666666666 to 17.8,32.8861226940039 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,32.8861226940039 to 20,36.3 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.25 to 2.5,20.474623991995998 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.474623991995998 to 5.2,23.18792800026803 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.18792800026803 to 7.4,25.398768303304504 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.398768303304504 to 10.1,28.11207231157654 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.11207231157654 to 12.6,30.62439083775435 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.62439083775435 to 15,33.04200272549067 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.04200272549067 to 17.8,36.3 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.3 to 20,39.75 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-cobyla-26d670a92051f0e3-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "fleet6-slsqp-8c95ab27aa2d8e8a-speed.png"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 210, slsqp, J = 2141.711 J/kg"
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
plot "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-8c95ab27aa2d8e8a-speed.svg"
reset
set title "Speed profiles v(x): fleet6, fleet.headway = 210, slsqp, J = 2141.711 J/kg"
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
plot "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d62728" title "train B1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 2 using 1:2 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 3 using 1:2 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 4 using 1:2 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 5 using 1:2 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2"
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "fleet6-slsqp-8c95ab27aa2d8e8a-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 210, slsqp, J = 2141.711 J/kg"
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
set object 9 rectangle from 0,3.5 to 2.5,6.71808126295637 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.71808126295637 to 5.2,9.41245070087344 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.41245070087344 to 7.4,11.607862835472533 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.607862835472533 to 10.1,14.302232273389603 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.302232273389603 to 12.6,16.797018789979482 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.797018789979482 to 15,19.20608053950623 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.20608053950623 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.966498476757398 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.966498476757398 to 7.4,15.025772678051485 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.025772678051485 to 10.1,17.553063743276045 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.553063743276045 to 12.6,19.935999528266684 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.935999528266684 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.00655412140517 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.00655412140517 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354013 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354013 to 5.2,16.40485614960158 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.40485614960158 to 7.4,18.55784522735886 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.55784522735886 to 10.1,21.200150004606424 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004606424 to 12.6,23.64672850205788 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.64672850205788 to 15,26.090362761603252 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.090362761603252 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.308169018198175 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.308169018198175 to 5.2,19.85060858696344 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696344 to 7.4,21.92222601336476 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.92222601336476 to 10.1,24.46466558213002 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.46466558213002 to 12.6,26.88873396561671 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.88873396561671 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831971 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831971 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.71808126295642 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.71808126295642 to 5.2,23.41245070087363 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.41245070087363 to 7.4,25.607862835472833 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.607862835472833 to 10.1,28.30223227339004 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.30223227339004 to 12.6,30.79701878998005 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.79701878998005 to 15,33.20608053950689 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053950689 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.5 to 20,40 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "fleet6-slsqp-8c95ab27aa2d8e8a-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): fleet6, fleet.headway = 210, slsqp, J = 2141.711 J/kg"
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
set object 9 rectangle from 0,3.5 to 2.5,6.71808126295637 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.71808126295637 to 5.2,9.41245070087344 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.41245070087344 to 7.4,11.607862835472533 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.607862835472533 to 10.1,14.302232273389603 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.302232273389603 to 12.6,16.797018789979482 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.797018789979482 to 15,19.20608053950623 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.20608053950623 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7 to 2.5,10.438740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.438740184575135 to 5.2,12.966498476757398 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,12.966498476757398 to 7.4,15.025772678051485 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.025772678051485 to 10.1,17.553063743276045 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.553063743276045 to 12.6,19.935999528266684 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.935999528266684 to 15,22.500016666666667 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500016666666667 to 17.8,26.00655412140517 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.00655412140517 to 20,29.5 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.5 to 2.5,13.762551372354013 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,13.762551372354013 to 5.2,16.40485614960158 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.40485614960158 to 7.4,18.55784522735886 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.55784522735886 to 10.1,21.200150004606424 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.200150004606424 to 12.6,23.64672850205788 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.64672850205788 to 15,26.090362761603252 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.090362761603252 to 17.8,29.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.5 to 20,33 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14 to 2.5,17.308169018198175 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.308169018198175 to 5.2,19.85060858696344 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,19.85060858696344 to 7.4,21.92222601336476 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,21.92222601336476 to 10.1,24.46466558213002 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.46466558213002 to 12.6,26.88873396561671 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,26.88873396561671 to 15,29.500016666666667 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.500016666666667 to 17.8,33.03387371831971 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.03387371831971 to 20,36.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.5 to 2.5,20.71808126295642 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,20.71808126295642 to 5.2,23.41245070087363 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.41245070087363 to 7.4,25.607862835472833 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.607862835472833 to 10.1,28.30223227339004 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.30223227339004 to 12.6,30.79701878998005 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,30.79701878998005 to 15,33.20608053950689 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.20608053950689 to 17.8,36.5 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 48 rectangle from 17.8,36.5 to 20,40 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
plot "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f77b4" title "train A1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d62728" title "train B1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 2 using 1:3 with lines linewidth 2 linecolor rgb "#2ca02c" title "train C1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 3 using 1:3 with lines linewidth 2 linecolor rgb "#ff7f0e" title "train D1 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 4 using 1:3 with lines linewidth 2 linecolor rgb "#9467bd" title "train A2 t(x)", "fleet6-slsqp-8c95ab27aa2d8e8a-profile.dat" index 5 using 1:3 with lines linewidth 2 linecolor rgb "#8c564b" title "train B2 t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f77b4" title "section occupied by the train A1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d62728" title "section occupied by the train B1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#2ca02c" title "section occupied by the train C1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#ff7f0e" title "section occupied by the train D1", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#9467bd" title "section occupied by the train A2", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#8c564b" title "section occupied by the train B2"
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
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649283293346 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649283293346 to 5.2,9.45201498369263 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.45201498369263 to 7.4,11.620535184017971 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620535184017971 to 10.1,14.281900884417256 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900884417256 to 12.6,16.74612838478696 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.74612838478696 to 15,19.147508298573232 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298573232 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839749 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839749 to 7.4,15.05275149835332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.05275149835332 to 10.1,17.49902076748361 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.49902076748361 to 12.6,19.890447985178803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985178803 to 15,22.500169599470077 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500169599470077 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664417037 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664417037 to 5.2,16.602038819036668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.602038819036668 to 7.4,18.720104426504516 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.720104426504516 to 10.1,21.319548581124142 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581124142 to 12.6,23.726441316883058 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316883058 to 15,26.193461500848404 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500848404 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340465 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340465 to 5.2,20.09262518521899 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.09262518521899 to 7.4,22.094322170157042 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.094322170157042 to 10.1,24.55415953898616 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.55415953898616 to 12.6,27.006754202804352 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.006754202804352 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.123982616626666 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.123982616626666 to 5.2,23.78534831702591 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.78534831702591 to 7.4,25.95386851735122 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.95386851735122 to 10.1,28.61523421775047 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.61523421775047 to 12.6,31.079461718120136 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718120136 to 15,33.48084163190639 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190639 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 9 rectangle from 0,3.5833333333333335 to 2.5,6.790649283293346 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.790649283293346 to 5.2,9.45201498369263 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.45201498369263 to 7.4,11.620535184017971 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.620535184017971 to 10.1,14.281900884417256 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.281900884417256 to 12.6,16.74612838478696 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.74612838478696 to 15,19.147508298573232 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.147508298573232 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.083333333333332 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.166666666666667 to 2.5,10.605406851241803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.605406851241803 to 5.2,13.059495056839749 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.059495056839749 to 7.4,15.05275149835332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.05275149835332 to 10.1,17.49902076748361 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.49902076748361 to 12.6,19.890447985178803 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,19.890447985178803 to 15,22.500169599470077 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.500169599470077 to 17.8,26.083333333333332 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.083333333333332 to 20,29.666666666666668 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,10.75 to 2.5,14.002594664417037 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.002594664417037 to 5.2,16.602038819036668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.602038819036668 to 7.4,18.720104426504516 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,18.720104426504516 to 10.1,21.319548581124142 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.319548581124142 to 12.6,23.726441316883058 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.726441316883058 to 15,26.193461500848404 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.193461500848404 to 17.8,29.666666666666668 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.666666666666668 to 20,33.25 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.333333333333334 to 2.5,17.635997067340465 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.635997067340465 to 5.2,20.09262518521899 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.09262518521899 to 7.4,22.094322170157042 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.094322170157042 to 10.1,24.55415953898616 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.55415953898616 to 12.6,27.006754202804352 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.006754202804352 to 15,29.66668333333333 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.66668333333333 to 17.8,33.27946665218675 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.27946665218675 to 20,36.833333333333336 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 41 rectangle from 0,17.916666666666668 to 2.5,21.123982616626666 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 42 rectangle from 2.5,21.123982616626666 to 5.2,23.78534831702591 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 43 rectangle from 5.2,23.78534831702591 to 7.4,25.95386851735122 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 44 rectangle from 7.4,25.95386851735122 to 10.1,28.61523421775047 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 45 rectangle from 10.1,28.61523421775047 to 12.6,31.079461718120136 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 46 rectangle from 12.6,31.079461718120136 to 15,33.48084163190639 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
set object 47 rectangle from 15,33.48084163190639 to 17.8,36.833333333333336 fillcolor rgb "#8c564b" fillstyle transparent solid 0.25 border linecolor rgb "#8c564b" behind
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
set object 4 rectangle from 7.4,7.637230838448373 to 10.1,10.056481543494064 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543494064 to 12.6,12.53413314547681 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.53413314547681 to 15,15.225107468051359 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468051359 to 17.8,18.88870692136743 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136743 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.86354948934051 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.86354948934051 to 5.2,9.490088436042152 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042152 to 7.4,11.630231281502748 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.630231281502748 to 10.1,14.256770228204392 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.256770228204392 to 12.6,16.688750734409613 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734409613 to 15,19.090524150813305 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150813305 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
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
set object 28 rectangle from 7.4,18.877090130051595 to 10.1,21.43014945803935 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.43014945803935 to 12.6,23.79733619922731 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.79733619922731 to 15,26.298053061752018 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.298053061752018 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.35879832253355 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.35879832253355 to 7.4,22.303897505116932 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.303897505116932 to 10.1,24.72314821016351 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016351 to 12.6,27.200799812146986 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812146986 to 15,29.89177413472244 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.89177413472244 to 17.8,33.555373588039984 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.555373588039984 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865878 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865878 to 7.4,7.637230838448373 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838448373 to 10.1,10.056481543494064 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543494064 to 12.6,12.53413314547681 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.53413314547681 to 15,15.225107468051359 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468051359 to 17.8,18.88870692136743 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.88870692136743 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.6666666666666665 to 2.5,6.86354948934051 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.86354948934051 to 5.2,9.490088436042152 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.490088436042152 to 7.4,11.630231281502748 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.630231281502748 to 10.1,14.256770228204392 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.256770228204392 to 12.6,16.688750734409613 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.688750734409613 to 15,19.090524150813305 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.090524150813305 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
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
set object 28 rectangle from 7.4,18.877090130051595 to 10.1,21.43014945803935 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.43014945803935 to 12.6,23.79733619922731 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.79733619922731 to 15,26.298053061752018 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.298053061752018 to 17.8,29.833333333333332 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,29.833333333333332 to 20,33.5 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,14.666666666666666 to 2.5,17.969265979359815 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,17.969265979359815 to 5.2,20.35879832253355 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.35879832253355 to 7.4,22.303897505116932 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.303897505116932 to 10.1,24.72314821016351 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,24.72314821016351 to 12.6,27.200799812146986 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.200799812146986 to 15,29.89177413472244 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,29.89177413472244 to 17.8,33.555373588039984 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.555373588039984 to 20,37.166666666666664 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865923 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865923 to 7.4,7.637230838448459 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838448459 to 10.1,10.056481543494188 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543494188 to 12.6,12.534133145476988 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476988 to 15,15.225107468051597 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468051597 to 17.8,18.888706921367756 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921367756 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887791226 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887791226 to 5.2,9.526823128496199 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128496199 to 7.4,11.637061694996548 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694996548 to 10.1,14.226899935701521 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935701521 to 12.6,16.624898306724646 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306724646 to 15,19.035089863738445 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.035089863738445 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365021964 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365021964 to 7.4,15.269728957358563 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358563 to 10.1,17.654681490824906 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.654681490824906 to 12.6,20.071296264899026 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.071296264899026 to 15,22.71332901786297 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.71332901786297 to 17.8,26.351213896188664 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896188664 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878527 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878527 to 5.2,16.9892903978065 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.9892903978065 to 7.4,19.028476939081145 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.028476939081145 to 10.1,21.531114967009117 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.531114967009117 to 12.6,23.869970307006515 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.869970307006515 to 15,26.404107291535883 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291535883 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.692131655865737 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.692131655865737 to 7.4,22.637230838448104 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.637230838448104 to 10.1,25.056481543493657 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.056481543493657 to 12.6,27.534133145476275 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.534133145476275 to 15,30.225107468050663 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.225107468050663 to 17.8,33.88870692136645 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.88870692136645 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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
set object 2 rectangle from 2.5,3.3025993126931485 to 5.2,5.692131655865923 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 3 rectangle from 5.2,5.692131655865923 to 7.4,7.637230838448459 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 4 rectangle from 7.4,7.637230838448459 to 10.1,10.056481543494188 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 5 rectangle from 10.1,10.056481543494188 to 12.6,12.534133145476988 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 6 rectangle from 12.6,12.534133145476988 to 15,15.225107468051597 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 7 rectangle from 15,15.225107468051597 to 17.8,18.888706921367756 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 8 rectangle from 17.8,18.888706921367756 to 20,22.5 fillcolor rgb "#1f77b4" fillstyle transparent solid 0.25 border linecolor rgb "#1f77b4" behind
set object 9 rectangle from 0,3.75 to 2.5,6.936984887791226 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 10 rectangle from 2.5,6.936984887791226 to 5.2,9.526823128496199 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 11 rectangle from 5.2,9.526823128496199 to 7.4,11.637061694996548 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 12 rectangle from 7.4,11.637061694996548 to 10.1,14.226899935701521 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 13 rectangle from 10.1,14.226899935701521 to 12.6,16.624898306724646 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 14 rectangle from 12.6,16.624898306724646 to 15,19.035089863738445 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 15 rectangle from 15,19.035089863738445 to 17.8,22.5 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 16 rectangle from 17.8,22.5 to 20,26.25 fillcolor rgb "#d62728" fillstyle transparent solid 0.25 border linecolor rgb "#d62728" behind
set object 17 rectangle from 0,7.5 to 2.5,10.938740184575135 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 18 rectangle from 2.5,10.938740184575135 to 5.2,13.335489365021964 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 19 rectangle from 5.2,13.335489365021964 to 7.4,15.269728957358563 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 20 rectangle from 7.4,15.269728957358563 to 10.1,17.654681490824906 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 21 rectangle from 10.1,17.654681490824906 to 12.6,20.071296264899026 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 22 rectangle from 12.6,20.071296264899026 to 15,22.71332901786297 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 23 rectangle from 15,22.71332901786297 to 17.8,26.351213896188664 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 24 rectangle from 17.8,26.351213896188664 to 20,30 fillcolor rgb "#2ca02c" fillstyle transparent solid 0.25 border linecolor rgb "#2ca02c" behind
set object 25 rectangle from 0,11.25 to 2.5,14.486652369878527 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 26 rectangle from 2.5,14.486652369878527 to 5.2,16.9892903978065 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 27 rectangle from 5.2,16.9892903978065 to 7.4,19.028476939081145 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 28 rectangle from 7.4,19.028476939081145 to 10.1,21.531114967009117 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 29 rectangle from 10.1,21.531114967009117 to 12.6,23.869970307006515 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 30 rectangle from 12.6,23.869970307006515 to 15,26.404107291535883 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 31 rectangle from 15,26.404107291535883 to 17.8,30 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 32 rectangle from 17.8,30 to 20,33.75 fillcolor rgb "#ff7f0e" fillstyle transparent solid 0.25 border linecolor rgb "#ff7f0e" behind
set object 33 rectangle from 0,15 to 2.5,18.302599312693147 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 34 rectangle from 2.5,18.302599312693147 to 5.2,20.692131655865737 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 35 rectangle from 5.2,20.692131655865737 to 7.4,22.637230838448104 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 36 rectangle from 7.4,22.637230838448104 to 10.1,25.056481543493657 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 37 rectangle from 10.1,25.056481543493657 to 12.6,27.534133145476275 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 38 rectangle from 12.6,27.534133145476275 to 15,30.225107468050663 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 39 rectangle from 15,30.225107468050663 to 17.8,33.88870692136645 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
set object 40 rectangle from 17.8,33.88870692136645 to 20,37.5 fillcolor rgb "#9467bd" fillstyle transparent solid 0.25 border linecolor rgb "#9467bd" behind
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

