# Several "hosts" on one machine for the cluster tests (sourced, not run): each a network
# namespace with its own address on a bridge made here, entered under a hostname of its own
# (cluster/netns-agent). Only the bridge's private subnet carries their traffic; the bridge has
# no address in the machine's own namespace, so nothing leaves it.
#
#   source "$here/netns_hosts.sh"
#   hosts_up c a b          # exits 77, saying why, where namespaces or bridges cannot be made
#   on_host a CMD...        # CMD on host a (its namespace, hostname a)
#   host_pids a             # the pids of every process on host a
#   kill_host a             # SIGKILL to every process of host a at once, as a power cut would
#   slurm_up DIR            # a Slurm on the hosts (cluster/local-slurm): slurmctld on the first,
#                           # a slurmd on each other; exports SLURM_CONF
#   hosts_down              # Slurm's jobs cancelled and its daemons stopped, every process on
#                           # the hosts killed, namespaces and bridge removed
#   OMPI_MCA_...            # exported: Open MPI launches by the agent, TCP on the subnet only
#
# Names carry this shell's pid, so a second test beside this one gets hosts of its own.

netns_src=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
netns_tag=$(printf %04x $(($$ % 65536)))
export STICKSLIP_NETNS_PREFIX=ss$netns_tag-
netns_bridge=ssbr$netns_tag
netns_subnet=10.238.38.0/24
netns_hosts=()
# Open MPI on these hosts, for mpirun and for Slurm's mpirun alike: launched by the agent (a
# launching daemon may not launch others), its own traffic and MPI's over TCP on the subnet.
# Unbound: every host has this machine's cores, and binding would put a rank of each on core 0.
export OMPI_MCA_plm_rsh_agent=$netns_src/cluster/netns-agent
export OMPI_MCA_plm_rsh_no_tree_spawn=1 OMPI_MCA_oob_tcp_if_include=$netns_subnet
export OMPI_MCA_btl=tcp,self OMPI_MCA_btl_tcp_if_include=$netns_subnet OMPI_MCA_pml=ob1
export OMPI_MCA_hwloc_base_binding_policy=none

host_ip() {
  local i
  for i in "${!netns_hosts[@]}"; do
    [[ ${netns_hosts[$i]} == "$1" ]] && echo "10.238.38.$((10 + i))" && return 0
  done
  return 1
}

on_host() { "$netns_src/cluster/netns-agent" "$@"; }

host_pids() { ip netns pids "$STICKSLIP_NETNS_PREFIX$1" 2>/dev/null; }

kill_host() {
  local left
  kill -KILL $(host_pids "$1") 2>/dev/null
  for _ in $(seq 100); do  # a process forked meanwhile
    left=$(host_pids "$1")
    [[ -z $left ]] && return 0
    kill -KILL $left 2>/dev/null
    sleep 0.05
  done
  echo "WARNING: processes on host $1 survived SIGKILL: $left"
  return 1
}

slurm_up() {
  local h conf nodes=()
  for h in "${netns_hosts[@]}"; do nodes+=("$h=$(host_ip "$h")"); done
  netns_slurm=$1
  conf=$(LOCAL_SLURM_AGENT=$netns_src/cluster/netns-agent "$netns_src/cluster/local-slurm" start "$1" "${nodes[@]}") || return 1
  eval "$conf"
}

hosts_down() {
  local h
  if [[ -n ${netns_slurm:-} ]]; then
    [[ -n ${SLURM_CONF:-} ]] && on_host "${netns_hosts[0]}" scancel --full --quiet -u root 2>/dev/null
    "$netns_src/cluster/local-slurm" stop "$netns_slurm"
    netns_slurm=""
  fi
  for h in "${netns_hosts[@]}"; do
    kill_host "$h" > /dev/null
    ip link del "ssv$netns_tag$h" 2>/dev/null
    ip netns del "$STICKSLIP_NETNS_PREFIX$h" 2>/dev/null
  done
  ip link del "$netns_bridge" 2>/dev/null
  netns_hosts=()
}

hosts_up() {
  local h ns i=${#netns_hosts[@]}
  command -v ip > /dev/null || { echo "SKIP: no ip command (iproute2)"; exit 77; }
  if ! ip link add "$netns_bridge" type bridge 2> "/tmp/$netns_bridge.err"; then
    echo "SKIP: cannot make a network bridge here (needs root and CAP_NET_ADMIN): $(cat "/tmp/$netns_bridge.err")"
    rm -f "/tmp/$netns_bridge.err"
    exit 77
  fi
  rm -f "/tmp/$netns_bridge.err"
  sysctl -q -w "net.ipv6.conf.$netns_bridge.disable_ipv6=1"  # no address of its own, not even link-local
  ip link set "$netns_bridge" up
  for h in "$@"; do
    ns=$STICKSLIP_NETNS_PREFIX$h
    if ! ip netns add "$ns" || ! ip netns exec "$ns" unshare --uts true; then
      hosts_down
      echo "SKIP: cannot make network and UTS namespaces here"
      exit 77
    fi
    netns_hosts+=("$h")
    ip link add "ssv$netns_tag$h" type veth peer name eth0 netns "$ns"
    sysctl -q -w "net.ipv6.conf.ssv$netns_tag$h.disable_ipv6=1"
    ip link set "ssv$netns_tag$h" master "$netns_bridge" up
    ip netns exec "$ns" sysctl -q -w net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
    ip -n "$ns" addr add "10.238.38.$((10 + i))/24" dev eth0
    ip -n "$ns" link set lo up
    ip -n "$ns" link set eth0 up
    i=$((i + 1))
  done
}
